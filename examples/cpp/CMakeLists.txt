# A program that uses an installed qmp:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/where/qmp/is/installed
#   cmake --build build-example && build-example/plan_example examples/double_l.yaml
cmake_minimum_required(VERSION 3.22)
project(qmp_example LANGUAGES CXX)

find_package(qmp CONFIG REQUIRED)

add_executable(plan_example main.cpp)
target_compile_options(plan_example PRIVATE -Wall -Wextra)
target_link_libraries(plan_example PRIVATE qmp::qmp)
