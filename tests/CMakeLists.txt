find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer, so that each layer builds and tests alone.
function(qmp_layer_tests name)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(qmp_${name}_tests ${srcs})
  target_link_libraries(qmp_${name}_tests PRIVATE ${T_DEPS} GTest::gtest_main)
  target_compile_definitions(qmp_${name}_tests PRIVATE
    QMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    QMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    QMP_CLI_PATH="$<TARGET_FILE:qmp_cli>")
  gtest_discover_tests(qmp_${name}_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${name})
endfunction()

qmp_layer_tests(spaces DEPS qmp_spaces)
qmp_layer_tests(planners DEPS qmp_planners)
qmp_layer_tests(robot DEPS qmp_robot)
qmp_layer_tests(collision DEPS qmp_collision)
qmp_layer_tests(problem DEPS qmp_problem)
qmp_layer_tests(bench DEPS qmp_bench)
qmp_layer_tests(view DEPS qmp_view)
qmp_layer_tests(cli DEPS qmp)
if(TARGET qmp_cli_tests)
  add_dependencies(qmp_cli_tests qmp_cli)
endif()

# Tests that call the checkers from several threads (also a layer's worth of
# its own, so that the ThreadSanitizer build of .ci/run builds only this).
qmp_layer_tests(threads DEPS qmp_problem)
