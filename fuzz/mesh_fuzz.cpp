// libFuzzer harness of mesh loading (qmp::collision::loadMesh, with
// assimp). The first byte picks the file's extension, which picks
// assimp's importer; the rest is the file.
// InputError is the expected answer to bad input; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.h"
#include "qmp/collision/mesh.h"
#include "qmp/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const qmp::fuzz::Scratch scratch("mesh", {});
  static const char* const kExtensions[] = {".stl", ".obj", ".dae", ".ply", ".off"};
  if (size == 0) return 0;
  const std::string path =
      scratch.write(std::string("mesh") + kExtensions[data[0] % 5], data + 1, size - 1);
  try {
    qmp::collision::loadMesh(path);
  } catch (const qmp::InputError&) {
  }
  return 0;
}
