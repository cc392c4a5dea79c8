// Private to collision/: the vertex welding and size limit of loadMesh.
#pragma once

#include <cstddef>
#include <string>

#include "qmp/collision/mesh.h"

namespace qmp::collision::detail {

/// The most triangles a mesh file may hold: 500,000 (a 25 MB binary STL),
/// which loads in about 2.5 s of one core and 0.25 GB on the 2-core
/// development machine (scripts/bench-large-mesh.sh); 1,000,000 took 5.3 s
/// and 0.47 GB, most of it FCL's bounding-volume tree (OBB fitting).
constexpr std::size_t kMaxMeshTriangles = 500000;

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
