# `cmake --install`: the headers, the layer libraries (static), the CLI, the
# Python module (cmake/Python.cmake) and the CMake package qmp, so that
# another project can
#   find_package(qmp CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE qmp::qmp)
# (examples/cpp; scripts/check-install.sh builds it against an install).
#
# Include after the targets and cmake/Python.cmake.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(qmp_layers spaces planners robot collision problem bench view)
set(qmp_layer_targets)
foreach(layer ${qmp_layers})
  set_target_properties(qmp_${layer} PROPERTIES EXPORT_NAME ${layer})
  list(APPEND qmp_layer_targets qmp_${layer})
endforeach()
target_compile_features(qmp INTERFACE cxx_std_17)

install(TARGETS ${qmp_layer_targets} qmp
        EXPORT qmpTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS qmp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/qmp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/qmp/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/qmp)

set(qmp_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/qmp)
if(NOT QMP_PYTHON_INSTALL_DIR)
  set(QMP_PYTHON_INSTALL_DIR lib/python3/dist-packages)
endif()
install(EXPORT qmpTargets NAMESPACE qmp:: DESTINATION ${qmp_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/qmpConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/qmpConfig.cmake
                              INSTALL_DESTINATION ${qmp_cmake_dir}
                              PATH_VARS QMP_PYTHON_INSTALL_DIR)
# 0.x: a new minor version may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/qmpConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/qmpConfig.cmake ${PROJECT_BINARY_DIR}/qmpConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/qmpImportedTargets.cmake
        DESTINATION ${qmp_cmake_dir})

# The installed package, built and run from outside (scripts/check-install.sh).
if(QMP_BUILD_TESTS AND NOT QMP_SANITIZE)
  add_test(NAME install_package
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-install.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(install_package PROPERTIES LABELS install)
endif()
