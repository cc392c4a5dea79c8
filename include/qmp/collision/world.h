/// @file
/// @brief The static obstacles of a scene: built once by World::Builder,
/// then immutable and shared const between every checker and thread.
///
/// Broad phase: each obstacle's world AABB is computed at build time, and a
/// query scans them (six comparisons each) before FCL's narrow phase runs on
/// the few that overlap. A linear scan keeps queries free of any mutable
/// state (FCL's broad-phase managers cache per-query data) and costs
/// microseconds for hundreds of obstacles; the thousands of triangles of a
/// mesh obstacle are culled by that mesh's own BVH in the narrow phase.
///
/// Primitives are solids, but FCL treats a mesh as its surface: a robot
/// part wholly inside a closed mesh obstacle does not touch it. Motions are
/// still safe, because a part that moves less than its own thickness per
/// checked state (the motion resolution rule) cannot cross a surface
/// unseen; only a start or goal already inside a mesh goes unnoticed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "qmp/collision/geometry.h"
#include "qmp/collision/mesh.h"
#include "qmp/robot/model.h"

namespace qmp::collision {

struct Obstacle {
  std::string name;
  Shape shape;
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< world pose of the shape frame
  Aabb box;                                               ///< world AABB
};

class World {
 public:
  class Builder;

  /// An empty world (robots then only collide with themselves).
  World() = default;

  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  bool empty() const { return obstacles_.empty(); }
  /// The union of all obstacle AABBs.
  const Aabb& bounds() const { return bounds_; }
  /// Index of the obstacle named `name`, -1 if none.
  int find(const std::string& name) const;

  /// Index of the first obstacle that `shape` at `pose` touches, -1 if none.
  /// `box` must be worldAabb(shape, pose).
  int firstContact(const Shape& shape, const Eigen::Isometry3d& pose, const Aabb& box) const;
  int firstContact(const Shape& shape, const Eigen::Isometry3d& pose) const {
    return firstContact(shape, pose, worldAabb(shape, pose));
  }
  /// Appends the index of every obstacle that `shape` at `pose` touches.
  void allContacts(const Shape& shape, const Eigen::Isometry3d& pose, const Aabb& box,
                   std::vector<int>& out) const;

  /// The thinnest obstacle part (Shape::thinnest, over obstacles of non-zero
  /// thickness); infinity for a world with none. A motion resolution at most
  /// min(this, the robot's thinnest part) keeps either from passing through
  /// the other between two checked states.
  double thinnestPart() const;

 private:
  std::vector<Obstacle> obstacles_;
  Aabb bounds_;
};

/// Collects obstacles; build() hands out the immutable world.
class World::Builder {
 public:
  /// `meshes` may be shared with the robot's ShapeFactory, so that a file
  /// used by both is loaded once.
  explicit Builder(std::shared_ptr<MeshCache> meshes = nullptr);

  /// Adds `geometry` placed at `pose` * geometry.origin.
  /// @throws qmp::InputError for a duplicate or empty name, a bad size, or a
  /// mesh that cannot be loaded; the message names the obstacle.
  Builder& add(const std::string& name, const robot::Geometry& geometry,
               const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  Builder& addBox(const std::string& name, const Eigen::Vector3d& sides,
                  const Eigen::Isometry3d& pose);
  Builder& addSphere(const std::string& name, double radius, const Eigen::Isometry3d& pose);
  Builder& addCylinder(const std::string& name, double radius, double length,
                       const Eigen::Isometry3d& pose);
  Builder& addMesh(const std::string& name, const std::string& path, const Eigen::Vector3d& scale,
                   const Eigen::Isometry3d& pose);

  std::shared_ptr<const World> build();

 private:
  ShapeFactory factory_;
  World world_;
};

}  // namespace qmp::collision
