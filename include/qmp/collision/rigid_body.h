/// @file
/// @brief A rigid body made of FCL primitives (boxes, spheres) among static
/// obstacle primitives, for the built-in 3-D problem (the double L-shape).
///
/// Each RigidBodyScene builds and owns its own FCL geometry, and a query
/// touches no shared mutable state (it uses FCL's geometry-and-transform
/// interface, not CollisionObjects whose transforms would have to be set),
/// so two checkers, or two threads on one checker, never interfere.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

namespace qmp::collision {

/// A box (full side lengths) or a sphere (radius in size.x()) placed in a frame.
struct Primitive {
  enum class Shape { Box, Sphere };
  Shape shape{Shape::Box};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};

  static Primitive box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre);
  /// The axis-aligned box between two corners.
  static Primitive boxBetween(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper);
  static Primitive sphere(double radius, const Eigen::Vector3d& centre);
};

class RigidBodyScene {
 public:
  RigidBodyScene(const std::vector<Primitive>& body, const std::vector<Primitive>& obstacles);
  ~RigidBodyScene();
  RigidBodyScene(RigidBodyScene&&) noexcept;
  RigidBodyScene& operator=(RigidBodyScene&&) noexcept;
  RigidBodyScene(const RigidBodyScene&) = delete;
  RigidBodyScene& operator=(const RigidBodyScene&) = delete;

  /// True if the body placed at `bodyPose` (body frame -> world) touches an obstacle.
  bool collides(const Eigen::Isometry3d& bodyPose) const;
  /// Farthest body point from the body origin (for displacement bounds).
  double bodyRadius() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace qmp::collision
