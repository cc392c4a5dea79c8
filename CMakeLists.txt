cmake_minimum_required(VERSION 3.22)
project(qmp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QMP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(QMP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(QMP_FUZZ "Build the libFuzzer harnesses of fuzz/ (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
if(QMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(QMP_TSAN "Build with -fsanitize=thread (.ci/run builds the thread tests so)" OFF)
if(QMP_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(cmake/Dependencies.cmake)
# include/qmp/version.h, from project(VERSION).
configure_file(include/qmp/version.h.in ${PROJECT_BINARY_DIR}/include/qmp/version.h @ONLY)

# One library per layer, so that the layering is enforced by the linker:
# planners/ sees spaces/ only, robot/ sees no obstacles, problem/ wires all.
function(qmp_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(qmp_${name} STATIC ${srcs})
  target_include_directories(qmp_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
  target_link_libraries(qmp_${name} PUBLIC ${L_DEPS})
  set_target_properties(qmp_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

qmp_layer(spaces DEPS qmp::ompl Eigen3::Eigen)
qmp_layer(planners DEPS qmp_spaces)
qmp_layer(robot DEPS Eigen3::Eigen urdfdom::urdfdom_model tinyxml2::tinyxml2)
qmp_layer(collision DEPS qmp_robot qmp_spaces fcl assimp::assimp)
qmp_layer(problem DEPS qmp_collision qmp_planners yaml-cpp nlohmann_json::nlohmann_json)
qmp_layer(bench DEPS qmp_problem)
qmp_layer(view DEPS qmp_problem)

add_library(qmp INTERFACE)
target_link_libraries(qmp INTERFACE qmp_view qmp_bench qmp_problem qmp_planners qmp_collision qmp_robot qmp_spaces)
# The generated qmp/version.h (installed beside the other headers).
target_include_directories(qmp INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)

file(GLOB app_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/qmp/*.cpp)
add_executable(qmp_cli ${app_srcs})
set_target_properties(qmp_cli PROPERTIES OUTPUT_NAME qmp)
target_link_libraries(qmp_cli PRIVATE qmp CLI11::CLI11)
include(cmake/Viewer.cmake)

# Benchmarks (bench/), built only where Google Benchmark is installed
# (Debian: libbenchmark-dev); they are not tests.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()

if(QMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QMP_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(fuzz)
endif()

if(QMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(viewer)
endif()

# The Python module (python/) and `cmake --install` with the CMake package.
include(cmake/Python.cmake)
include(cmake/Install.cmake)

# Doxygen HTML of the public headers (target qmp_docs).
include(cmake/Docs.cmake)
