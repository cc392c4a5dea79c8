// Private to collision/: nearest ray hits on a triangle mesh, through a
// bounding-box tree, for thinnestMeshPart on large meshes.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "qmp/collision/mesh.h"

namespace qmp::collision::detail {

/// Distance along the ray to the triangle, or infinity (Moller-Trumbore).
double rayTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                   const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// An axis-aligned box tree over a mesh's triangles (median splits, up to
/// 4 triangles a leaf). Built in O(n log n); it answers what a scan of
/// every triangle would, visiting only the boxes the ray can reach.
class RayTree {
 public:
  explicit RayTree(const TriangleMesh& mesh);

  /// The smallest distance d > minDistance along the ray (origin, unit-free
  /// dir) to a triangle other than `skip`, or infinity.
  double nearest(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double minDistance,
                 std::size_t skip) const;

 private:
  struct Node {
    Eigen::Vector3d lower, upper;
    int left{-1}, right{-1};  ///< children, or -1 for a leaf
    int first{0}, count{0};
  };
  int build(int first, int count);

  const TriangleMesh& mesh_;
  std::vector<int> order_;  ///< triangle indices, leaves contiguous
  std::vector<Eigen::Vector3d> centroid_;
  std::vector<Node> nodes_;
};

}  // namespace qmp::collision::detail
