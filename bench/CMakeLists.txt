# Google Benchmark programs: measurements, not tests (ctest does not run
# them). Results and commands: benchmarks/collision.md.
add_executable(qmp_collision_bench collision_bench.cpp)
target_link_libraries(qmp_collision_bench PRIVATE qmp_problem benchmark::benchmark)
target_compile_definitions(qmp_collision_bench PRIVATE
  QMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  QMP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
