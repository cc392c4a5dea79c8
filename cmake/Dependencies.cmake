# All dependencies come from Debian packages (see .ci/run).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
# tinyxml2 and OMPL: targets made by hand (shared with qmpConfig.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/qmpImportedTargets.cmake)
