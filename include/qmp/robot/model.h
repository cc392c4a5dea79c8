/// @file
/// @brief The robot's kinematic tree, split the Pinocchio way: a const Model
/// (tree, placements, limits, geometry descriptions) and a mutable Data
/// (every buffer forward kinematics writes). The robot layer knows nothing
/// of obstacles.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace qmp::robot {

enum class BaseType { Fixed, Planar, Floating };
enum class JointType { Revolute, Continuous, Prismatic, Fixed };

/// A URDF <collision> or <visual> element.
struct Geometry {
  enum class Kind { Box, Sphere, Cylinder, Mesh };
  Kind kind{Kind::Box};
  /// Box: full side lengths. Sphere: (r, 0, 0). Cylinder: (r, length, 0).
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  std::string meshPath;  ///< resolved absolute path, meshes only
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< in the link frame
};

struct Link {
  std::string name;
  int parentJoint{-1};  ///< -1 for the root link
  std::vector<Geometry> collision;
  std::vector<Geometry> visual;
};

struct Joint {
  std::string name;
  JointType type{JointType::Fixed};
  int parentLink{-1};
  int childLink{-1};
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< parent link -> joint frame
  Eigen::Vector3d axis{Eigen::Vector3d::UnitX()};
  double lower{0.0}, upper{0.0};  ///< continuous joints: [-pi, pi]
  int dof{-1};                    ///< index into q, -1 for fixed and mimic joints
  /// Master joint index, -1 if not a mimic joint. Chains of mimics are
  /// collapsed when loading, so the master is always a dof joint and
  /// multiplier/offset map the master's value to this joint's value.
  int mimicOf{-1};
  double multiplier{1.0}, offset{0.0};
};

/// The const description. Links are ordered so that a parent comes before
/// its children; joints[i] is the parent joint of its childLink.
struct Model {
  std::string name;
  std::string sourcePath;  ///< the URDF file, for messages
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<int> dofJoints;  ///< joint index of each dof, in q order
  BaseType base{BaseType::Fixed};
  /// Problems that do not stop planning, e.g. a visual mesh that is missing.
  std::vector<std::string> warnings;

  std::size_t dofCount() const { return dofJoints.size(); }
  /// -1 if there is no such link/joint.
  int linkIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
};

/// Buffers written by the algorithms; one per thread or per level.
struct Data {
  explicit Data(const Model& model);
  std::vector<Eigen::Isometry3d> linkPose;  ///< world pose of each link
  std::vector<double> jointValue;           ///< value of each joint (mimic resolved)
};

/// Computes every link's world pose in one pass, with no allocation.
/// @param basePose world pose of the root link (identity for a fixed base).
/// @param q the dofs, in model.dofJoints order (size model.dofCount()).
void forwardKinematics(const Model& model, Data& data, const Eigen::Isometry3d& basePose,
                       const double* q);

/// Computes the world poses of `links` only, which must hold every ancestor
/// of each of its links and be sorted (parent first), as withAncestors
/// returns it; the other poses in `data` are left as they were. A nested
/// robot's checker poses its own links, not the whole robot's.
void forwardKinematics(const Model& model, Data& data, const Eigen::Isometry3d& basePose,
                       const double* q, const std::vector<int>& links);

/// `links` and all their ancestors, sorted: the links whose poses
/// forwardKinematics must compute before those of `links` are known.
std::vector<int> withAncestors(const Model& model, const std::vector<int>& links);

}  // namespace qmp::robot
