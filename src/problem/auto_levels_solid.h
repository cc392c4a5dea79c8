// A triangle mesh read as a solid, for the inscribed sphere of automatic
// levels and the point-in-mesh depth of the nesting check. Meshes come as
// they are exported: faces stored twice (once per orientation), vertices
// repeated per face (STL), small seams, several closed parts. So the mesh
// is cleaned first (vertices welded, repeated faces kept once) and the
// inside test is the generalized winding number (Jacobson et al. 2013),
// which stays right across small holes where ray parity flips.
// Private to problem/.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "qmp/collision/mesh.h"

namespace qmp::problem::detail {

struct SolidMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  Eigen::Vector3d lower{Eigen::Vector3d::Zero()}, upper{Eigen::Vector3d::Zero()};
  std::size_t repeatedFaces{0};  ///< faces dropped as repeats of another
  std::size_t boundaryEdges{0};  ///< edges used by an odd number of faces
  bool degenerate{false};        ///< no triangle of non-zero area
};

/// Welds vertices closer than 1e-7 of the bounding-box diagonal and keeps
/// each face (as a set of three vertices) once, in its first orientation.
SolidMesh makeSolid(const collision::TriangleMesh& mesh);

/// The generalized winding number of `p`: about +-1 inside a closed
/// consistently wound part, 0 outside, about 2 inside two nested parts.
double windingNumber(const SolidMesh& mesh, const Eigen::Vector3d& p);

/// Distance from `p` to the nearest triangle.
double surfaceDistance(const SolidMesh& mesh, const Eigen::Vector3d& p);

/// > 0 inside (|winding number| >= 0.6, a margin over the 1/2 of a surface): the distance to the
/// surface; < 0 outside: minus that distance.
double solidDepth(const SolidMesh& mesh, const Eigen::Vector3d& p);

/// The largest sphere found inside a mesh.
struct InscribedSphere {
  bool found{false};
  Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
  double radius{0.0};
  std::size_t candidates{0};  ///< candidate centres tried
  std::string note;           ///< what was done, or why nothing was found
};

/// Candidate centres on a grid over the bounding box and at medial points
/// (half way along inward rays from face centres), each kept if inside and
/// scored by its distance to the surface; the best few are then refined by
/// a pattern search. `planar`: centres only in the plane z = 0 (a disk for
/// an SE(2) body, whose motion is in that plane). Work is bounded by about
/// `budget` point-triangle evaluations (a fixed count: deterministic).
InscribedSphere largestInscribedSphere(const SolidMesh& mesh, bool planar, double budget = 4e7);

}  // namespace qmp::problem::detail
