# Imported targets that the dependencies' own CMake files do not define,
# made the same way for qmp's build and for projects that find qmp
# (qmpConfig.cmake includes this file). Needs Boost found first.

# Debian's tinyxml2 may come without a CMake config.
if(NOT TARGET tinyxml2::tinyxml2)
  find_package(tinyxml2 QUIET)
endif()
if(NOT TARGET tinyxml2::tinyxml2)
  find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)
  add_library(tinyxml2::tinyxml2 UNKNOWN IMPORTED)
  set_target_properties(tinyxml2::tinyxml2 PROPERTIES IMPORTED_LOCATION ${TINYXML2_LIBRARY})
endif()

# OMPL's CMake config exports no target and `pkg-config ompl` forces
# -std=c++14, so the library and headers are found by hand.
if(NOT TARGET qmp::ompl)
  find_library(OMPL_LIBRARY NAMES ompl REQUIRED)
  find_path(OMPL_INCLUDE_DIR ompl/base/Planner.h PATH_SUFFIXES ompl-1.5 REQUIRED)
  add_library(qmp::ompl INTERFACE IMPORTED)
  target_include_directories(qmp::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
  target_link_libraries(qmp::ompl INTERFACE ${OMPL_LIBRARY} Boost::serialization
                        Boost::filesystem Boost::system)
endif()
