# libFuzzer harnesses of the input readers (-DQMP_FUZZ=ON, clang only; run
# them with scripts/fuzz.sh). Each harness is built from the sources of the
# reader it drives, with -fsanitize=fuzzer,address,undefined, so that a fuzz
# build compiles a handful of files rather than the whole project.
set(src ${PROJECT_SOURCE_DIR}/src)

function(qmp_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(qmp_fuzz_${name} ${name}_fuzz.cpp ${F_SOURCES})
  target_include_directories(qmp_fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(qmp_fuzz_${name} PRIVATE QMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -fno-omit-frame-pointer)
  target_compile_options(qmp_fuzz_${name} PRIVATE ${flags} -g)
  target_link_options(qmp_fuzz_${name} PRIVATE ${flags})
  target_link_libraries(qmp_fuzz_${name} PRIVATE ${F_DEPS})
endfunction()

qmp_fuzzer(yaml SOURCES ${src}/problem/spec_yaml.cpp DEPS Eigen3::Eigen yaml-cpp)
qmp_fuzzer(cfg SOURCES ${src}/problem/spec_cfg.cpp DEPS Eigen3::Eigen)
file(GLOB robot_srcs CONFIGURE_DEPENDS ${src}/robot/*.cpp)
qmp_fuzzer(urdf SOURCES ${robot_srcs}
           DEPS Eigen3::Eigen urdfdom::urdfdom_model tinyxml2::tinyxml2)
qmp_fuzzer(mesh SOURCES ${src}/collision/mesh.cpp ${src}/collision/mesh_weld.cpp
                      ${src}/collision/collada_guard.cpp
           DEPS Eigen3::Eigen assimp::assimp tinyxml2::tinyxml2)

add_custom_target(qmp_fuzzers DEPENDS qmp_fuzz_yaml qmp_fuzz_cfg qmp_fuzz_urdf qmp_fuzz_mesh)
