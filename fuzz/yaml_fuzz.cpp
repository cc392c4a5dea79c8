// libFuzzer harness of the YAML problem reader (qmp::problem::loadProblemYaml).
// InputError is the expected answer to bad input; any other exception, a
// crash, a hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "qmp/error.h"
#include "qmp/problem/spec_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const qmp::fuzz::Scratch scratch("yaml", {QMP_SOURCE_DIR "/tests/problem/data/spec"});
  const std::string path = scratch.write("problem.yaml", data, size);
  try {
    qmp::problem::loadProblemYaml(path);
  } catch (const qmp::InputError&) {
  }
  return 0;
}
