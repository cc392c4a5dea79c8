// libFuzzer harness of the OMPL.app .cfg reader (qmp::problem::loadProblemCfg).
// InputError is the expected answer to bad input; anything else is a bug.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "qmp/error.h"
#include "qmp/problem/spec_cfg.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const qmp::fuzz::Scratch scratch("cfg", {QMP_SOURCE_DIR "/tests/problem/data/spec"});
  const std::string path = scratch.write("problem.cfg", data, size);
  try {
    qmp::problem::loadProblemCfg(path);
  } catch (const qmp::InputError&) {
  }
  return 0;
}
