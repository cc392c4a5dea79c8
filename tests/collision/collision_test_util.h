// Hand-built robot models for the collision tests (no URDF needed).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "qmp/robot/model.h"

namespace qmp::collision::test {

inline std::string dataPath(const std::string& file) {
  return std::string(QMP_SOURCE_DIR) + "/tests/collision/data/" + file;
}

inline Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

inline robot::Geometry box(const Eigen::Vector3d& sides, const Eigen::Isometry3d& origin) {
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Box;
  g.size = sides;
  g.origin = origin;
  return g;
}

inline robot::Geometry sphere(double radius, const Eigen::Isometry3d& origin) {
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Sphere;
  g.size = Eigen::Vector3d(radius, 0.0, 0.0);
  g.origin = origin;
  return g;
}

inline robot::Geometry cylinder(double radius, double length, const Eigen::Isometry3d& origin) {
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Cylinder;
  g.size = Eigen::Vector3d(radius, length, 0.0);
  g.origin = origin;
  return g;
}

inline robot::Geometry mesh(const std::string& path, const Eigen::Vector3d& scale,
                            const Eigen::Isometry3d& origin) {
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Mesh;
  g.meshPath = path;
  g.scale = scale;
  g.origin = origin;
  return g;
}

/// Builds a Model the way the URDF loader does: parents first, joints[i]
/// the parent joint of its child, dofs numbered in insertion order.
class ModelBuilder {
 public:
  explicit ModelBuilder(const std::string& rootName, std::vector<robot::Geometry> collision = {}) {
    model_.name = "test_robot";
    robot::Link root;
    root.name = rootName;
    root.collision = std::move(collision);
    model_.links.push_back(std::move(root));
  }

  /// Adds a link below `parent` through a joint; returns the joint index.
  int add(const std::string& name, const std::string& parent, robot::JointType type,
          const Eigen::Isometry3d& origin, const Eigen::Vector3d& axis,
          std::vector<robot::Geometry> collision, double lower = -3.0, double upper = 3.0) {
    robot::Joint j;
    j.name = name + "_joint";
    j.type = type;
    j.parentLink = model_.linkIndex(parent);
    j.childLink = static_cast<int>(model_.links.size());
    j.origin = origin;
    j.axis = axis.normalized();
    j.lower = lower;
    j.upper = upper;
    const int index = static_cast<int>(model_.joints.size());
    if (type != robot::JointType::Fixed) {
      j.dof = static_cast<int>(model_.dofJoints.size());
      model_.dofJoints.push_back(index);
    }
    model_.joints.push_back(j);
    robot::Link link;
    link.name = name;
    link.parentJoint = index;
    link.collision = std::move(collision);
    model_.links.push_back(std::move(link));
    return index;
  }

  /// Makes joint `follower` (added as a moving joint) mimic `master`.
  void mimic(int follower, int master, double multiplier, double offset) {
    robot::Joint& j = model_.joints[static_cast<std::size_t>(follower)];
    model_.dofJoints.erase(model_.dofJoints.begin() + j.dof);
    for (robot::Joint& other : model_.joints) {
      if (other.dof > j.dof) --other.dof;
    }
    j.dof = -1;
    j.mimicOf = master;
    j.multiplier = multiplier;
    j.offset = offset;
  }

  std::shared_ptr<const robot::Model> build() const {
    return std::make_shared<const robot::Model>(model_);
  }

 private:
  robot::Model model_;
};

/// A planar arm in the xy plane: `base` (a 0.2 m box at the origin),
/// `link1` (a 1 m bar along x, turning about z at the origin) and `link2`
/// (a 0.9 m bar turning about z at x = 1). Folded (q2 = pi), link2 lies
/// back over link1 and reaches into the base.
inline std::shared_ptr<const robot::Model> planarArm() {
  ModelBuilder b("base", {box({0.2, 0.2, 0.1}, at(0, 0, 0))});
  b.add("link1", "base", robot::JointType::Revolute, at(0, 0, 0), Eigen::Vector3d::UnitZ(),
        {box({0.85, 0.1, 0.1}, at(0.575, 0, 0))});
  b.add("link2", "link1", robot::JointType::Revolute, at(1, 0, 0), Eigen::Vector3d::UnitZ(),
        {box({0.9, 0.1, 0.1}, at(0.5, 0, 0))});
  return b.build();
}

}  // namespace qmp::collision::test
