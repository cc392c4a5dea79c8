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

namespace {

/// True if a COLLADA index list (<p>, <vcount>, <v>) holds a token that is
/// not a number: assimp 5.2 (Debian) then never returns from ReadFile
/// (fuzz/known/collada_index_token_hang.dae; docs/fuzzing.md). Such inputs
/// are skipped, so that the harness looks for other faults.
bool hangsAssimpsCollada(const std::string& text) {
  for (const char* tag : {"<p>", "<vcount>", "<v>"}) {
    const std::string open(tag), close = "</" + open.substr(1);
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      const std::size_t begin = at + open.size(), end = text.find(close, begin);
      const std::string list = text.substr(begin, end == std::string::npos ? end : end - begin);
      if (list.find_first_not_of("0123456789 \t\r\n") != std::string::npos) return true;
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const qmp::fuzz::Scratch scratch("mesh", {});
  static const char* const kExtensions[] = {".stl", ".obj", ".dae", ".ply", ".off"};
  if (size == 0) return 0;
  if (data[0] % 5 == 2 &&
      hangsAssimpsCollada(std::string(reinterpret_cast<const char*>(data) + 1, size - 1)))
    return 0;
  const std::string path =
      scratch.write(std::string("mesh") + kExtensions[data[0] % 5], data + 1, size - 1);
  try {
    qmp::collision::loadMesh(path);
  } catch (const qmp::InputError&) {
  }
  return 0;
}
