#include "mesh_weld.h"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <unordered_map>

#include "qmp/error.h"

namespace qmp::collision::detail {
namespace {

struct Position {
  std::uint64_t bits[3];
  bool operator==(const Position& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};

struct PositionHash {
  std::size_t operator()(const Position& p) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (const std::uint64_t b : p.bits) {
      h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
    }
    return static_cast<std::size_t>(h ^ (h >> 33));
  }
};

Position positionOf(const Eigen::Vector3d& v) {
  Position p;
  for (int i = 0; i < 3; ++i) {
    const double x = v[i] == 0.0 ? 0.0 : v[i];  // -0 and +0 are one position
    std::memcpy(&p.bits[i], &x, sizeof x);
  }
  return p;
}

bool endsWithStl(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".stl";
}

}  // namespace

void weldIdenticalVertices(TriangleMesh& mesh) {
  std::unordered_map<Position, int, PositionHash> index;
  index.reserve(mesh.vertices.size());
  std::vector<int> renumber(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto [it, added] =
        index.emplace(positionOf(mesh.vertices[i]), static_cast<int>(kept.size()));
    if (added) kept.push_back(mesh.vertices[i]);
    renumber[i] = it->second;
  }
  for (Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) t[k] = renumber[static_cast<std::size_t>(t[k])];
  }
  kept.shrink_to_fit();
  mesh.vertices = std::move(kept);
}

void checkTriangleCount(const std::string& path, std::size_t count) {
  if (count <= kMaxMeshTriangles) return;
  throw InputError("mesh '" + path + "': " + std::to_string(count) + " triangles, more than the " +
                   std::to_string(kMaxMeshTriangles) + " a mesh may have");
}

void checkTriangleCount(const std::string& path) {
  if (!endsWithStl(path)) return;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  if (!in || size < 84) return;
  in.seekg(80);
  std::uint32_t count = 0;
  in.read(reinterpret_cast<char*>(&count), sizeof count);  // little-endian, as x86 reads it
  // Only a binary STL has exactly this size; an ASCII one is read and
  // counted after.
  if (in && size == 84 + 50 * static_cast<std::uint64_t>(count)) checkTriangleCount(path, count);
}

}  // namespace qmp::collision::detail
