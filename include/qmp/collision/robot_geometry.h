/// @file
/// @brief The collision shapes of a robot's links, built once from a
/// robot::Model and shared read-only by every checker of every level and
/// thread (a nested robot's levels differ only in which links are active).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "qmp/collision/geometry.h"
#include "qmp/robot/model.h"

namespace qmp::collision {

/// One <collision> element of a link.
struct LinkShape {
  int link{-1};
  Shape shape;
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< in the link frame
};

class RobotGeometry {
 public:
  /// Builds a shape for every <collision> of every link; meshes go through
  /// `factory`, so robots and worlds that share it share their meshes.
  /// @throws qmp::InputError naming the link for a bad size or mesh.
  RobotGeometry(const robot::Model& model, ShapeFactory& factory);
  /// Same, with a factory of its own.
  explicit RobotGeometry(const robot::Model& model);

  /// All shapes, grouped by link in link order.
  const std::vector<LinkShape>& shapes() const { return shapes_; }
  std::size_t linkCount() const { return begin_.size() - 1; }
  /// Shapes of `link` are shapes()[linkBegin(link), linkEnd(link)).
  int linkBegin(int link) const { return begin_[static_cast<std::size_t>(link)]; }
  int linkEnd(int link) const { return begin_[static_cast<std::size_t>(link) + 1]; }
  bool hasShapes(int link) const { return linkBegin(link) != linkEnd(link); }

 private:
  std::vector<LinkShape> shapes_;
  std::vector<int> begin_;
};

/// The thinnest part (Shape::thinnest) of the shapes of the links in
/// `activeLinks` (empty: all links). Flat shapes (thickness 0) are skipped,
/// since a step of the other body's thickness still catches them; returns
/// infinity if no shape has a thickness. The default motion resolution, in
/// metres, is min(this, World::thinnestPart()).
double thinnestPart(const RobotGeometry& geometry, const std::vector<bool>& activeLinks = {});

}  // namespace qmp::collision
