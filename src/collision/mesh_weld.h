// Private to collision/: the vertex welding and size limit of loadMesh.
#pragma once

#include <cstddef>
#include <string>

#include "qmp/collision/mesh.h"

namespace qmp::collision::detail {

/// The most triangles a mesh file may hold: 2,000,000 (a 100 MB binary
/// STL). Loading 1,000,000 takes about 2 s of one core and 0.5 GB here
/// (scripts/bench-large-mesh.sh), most of it FCL's bounding-volume tree.
constexpr std::size_t kMaxMeshTriangles = 2000000;

/// Merges vertices at exactly the same position (in first-appearance
/// order) and renumbers the triangles: what assimp's
/// aiProcess_JoinIdenticalVertices does for positions, in linear time
/// (that step took 4 s on a 1,000,000-triangle STL).
void weldIdenticalVertices(TriangleMesh& mesh);

/// Refuses a file with more than kMaxMeshTriangles triangles before it is
/// read, where the header says how many (binary STL), and refuses `count`
/// triangles after. @throws qmp::InputError naming the file and the count.
void checkTriangleCount(const std::string& path);
void checkTriangleCount(const std::string& path, std::size_t count);

}  // namespace qmp::collision::detail
