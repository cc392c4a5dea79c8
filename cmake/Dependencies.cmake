# All dependencies come from Debian packages (see .ci/run).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 QUIET)
if(NOT TARGET tinyxml2::tinyxml2)
  find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)
  add_library(tinyxml2::tinyxml2 UNKNOWN IMPORTED)
  set_target_properties(tinyxml2::tinyxml2 PROPERTIES IMPORTED_LOCATION ${TINYXML2_LIBRARY})
endif()

# OMPL's CMake config exports no target and `pkg-config ompl` forces
# -std=c++14, so the library and headers are found by hand.
find_library(OMPL_LIBRARY NAMES ompl REQUIRED)
find_path(OMPL_INCLUDE_DIR ompl/base/Planner.h PATH_SUFFIXES ompl-1.5 REQUIRED)
add_library(qmp::ompl INTERFACE IMPORTED)
target_include_directories(qmp::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(qmp::ompl INTERFACE ${OMPL_LIBRARY} Boost::serialization
                      Boost::filesystem Boost::system)
