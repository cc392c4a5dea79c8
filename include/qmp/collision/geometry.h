/// @file
/// @brief Collision shapes: FCL geometry built from robot::Geometry, with the
/// sizes that motion resolution and displacement bounds are derived from.
///
/// A Shape is built once and then only read: its FCL geometry is shared
/// between every checker and thread. Queries go through FCL's
/// geometry-level fcl::collide(geometry, transform, geometry, transform),
/// which takes const geometry, builds its solver on the stack, and for
/// OBB meshes uses the oriented traversal that reads the BVH without
/// copying or transforming it. No fcl::CollisionObject is used, because its
/// constructor writes the shared geometry's cached local AABB.
///
/// Why OBB and not OBBRSS: a mesh against a primitive (a link hull against a
/// box obstacle) first bounds the primitive by one BV of the mesh's type.
/// FCL 0.7 has closed forms of that for OBB (box, sphere, cylinder, ...) but
/// fits an OBBRSS from the covariance of the primitive's corners, with an
/// eigen-decomposition, on every call: half of the KUKA benchmark's time
/// went there. OBBRSS is better only for distance queries, which qmp does
/// not make.
#pragma once

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include <fcl/geometry/collision_geometry.h>
#include <Eigen/Geometry>

#include "qmp/collision/mesh.h"
#include "qmp/robot/model.h"

namespace qmp::collision {

/// Axis-aligned box; the default one is empty and overlaps nothing.
struct Aabb {
  Eigen::Vector3d lower{Eigen::Vector3d::Constant(INFINITY)};
  Eigen::Vector3d upper{Eigen::Vector3d::Constant(-INFINITY)};

  bool overlaps(const Aabb& o) const {
    return lower.x() <= o.upper.x() && o.lower.x() <= upper.x() && lower.y() <= o.upper.y() &&
           o.lower.y() <= upper.y() && lower.z() <= o.upper.z() && o.lower.z() <= upper.z();
  }
  void extend(const Aabb& o) {
    lower = lower.cwiseMin(o.lower);
    upper = upper.cwiseMax(o.upper);
  }
};

/// One collision geometry in its own frame (primitives are centred there,
/// cylinders along z, as in URDF).
struct Shape {
  robot::Geometry::Kind kind{robot::Geometry::Kind::Box};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};  ///< as robot::Geometry::size (primitives)
  std::shared_ptr<const TriangleMesh> mesh;       ///< meshes only
  std::shared_ptr<const fcl::CollisionGeometryd> geometry;
  Eigen::Vector3d localCenter{Eigen::Vector3d::Zero()};      ///< local AABB centre
  Eigen::Vector3d localHalfExtent{Eigen::Vector3d::Zero()};  ///< local AABB half sides
  /// Thickness of the thinnest part: the smallest box side, the diameter,
  /// or for meshes the estimate of thinnestMeshPart. 0 for flat meshes.
  double thinnest{0.0};
};

Shape makeBox(const Eigen::Vector3d& sides);
Shape makeSphere(double radius);
Shape makeCylinder(double radius, double length);
/// Builds an OBB BVH over the mesh (which must pass loadMesh's checks).
Shape makeMesh(std::shared_ptr<const TriangleMesh> mesh);

/// Robust estimate of the thickness of a mesh's thinnest part:
/// the smaller of (a) the smallest side of the BVH's root OBB (exact for
/// convex, box-like meshes) and (b) the 10th percentile of the local
/// thickness measured by casting a ray inwards from up to 256 triangle
/// centroids (spread evenly over the triangle list) to the nearest other
/// triangle. (b) catches thin plates and rods of non-convex meshes, which
/// the OBB misses; the percentile, not the minimum, keeps a few sliver
/// triangles at sharp edges from driving the estimate to 0. Inwards is set
/// by the sign of the mesh's volume; for open meshes both sides are tried.
/// Returns 0 for a flat mesh.
double thinnestMeshPart(const TriangleMesh& mesh, double obbSmallestSide);

/// World AABB of `shape` placed at `pose`.
Aabb worldAabb(const Shape& shape, const Eigen::Isometry3d& pose);

/// Exact overlap test (FCL narrow phase).
bool intersects(const Shape& a, const Eigen::Isometry3d& poseA, const Shape& b,
                const Eigen::Isometry3d& poseB);

/// Upper bound on the distance from `point` of any point of `shape` placed
/// at `pose` (exact for boxes and meshes, which attain it at a vertex).
double maxDistanceToPoint(const Shape& shape, const Eigen::Isometry3d& pose,
                          const Eigen::Vector3d& point);
/// Upper bound on the distance of any point of `shape` at `pose` from the
/// line through `point` along unit `direction` (exact for boxes and meshes).
double maxDistanceToLine(const Shape& shape, const Eigen::Isometry3d& pose,
                         const Eigen::Vector3d& point, const Eigen::Vector3d& direction);
/// The bounding radius of a geometry about its link origin, where `origin`
/// places the shape in the link frame.
inline double boundingRadius(const Shape& shape, const Eigen::Isometry3d& origin) {
  return maxDistanceToPoint(shape, origin, Eigen::Vector3d::Zero());
}

/// Builds shapes from robot::Geometry; mesh shapes (the BVH) are built once
/// per (file, scale) and shared. Not thread-safe; use it while building.
class ShapeFactory {
 public:
  explicit ShapeFactory(std::shared_ptr<MeshCache> meshes = nullptr);

  /// The shape of `geometry` (its origin is not applied). `owner` names the
  /// link or obstacle in error messages ("link 'panda_hand'").
  /// @throws qmp::InputError for a non-positive or non-finite size, and as
  /// loadMesh does.
  Shape make(const robot::Geometry& geometry, const std::string& owner);

  MeshCache& meshes() { return *meshes_; }

 private:
  std::shared_ptr<MeshCache> meshes_;
  std::map<std::pair<std::string, std::array<double, 3>>, Shape> meshShapes_;
};

}  // namespace qmp::collision
