/// @file
/// @brief The plain description of a planning problem, as read from a file.
///
/// A ProblemSpec is what a problem file says, checked and with its paths
/// resolved, but nothing is built from it yet: no robot model, no collision
/// geometry, no OMPL space. Keeping the reader apart from the builder lets
/// the file formats (YAML, OMPL.app .cfg) be tested without meshes or
/// planners, and lets the builder trust its input. The format is documented
/// in docs/problem-format.md.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "qmp/robot/model.h"

namespace qmp::problem {

/// A rigid placement. Files give the rotation as roll-pitch-yaw (radians,
/// URDF convention R = Rz(yaw) Ry(pitch) Rx(roll)), as a quaternion in ROS
/// order [x, y, z, w], or (OMPL.app .cfg) as an axis and an angle.
struct PoseSpec {
  Eigen::Vector3d xyz{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond rotation{Eigen::Quaterniond::Identity()};

  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation.toRotationMatrix();
    pose.translation() = xyz;
    return pose;
  }
};

/// The URDF convention: fixed axes x, then y, then z.
inline Eigen::Quaterniond rotationFromRpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

/// One obstacle of the world. Sizes follow robot::Geometry so that the
/// collision layer reads both the same way.
struct ShapeSpec {
  enum class Kind { Box, Sphere, Cylinder, Mesh };
  Kind kind{Kind::Box};
  /// Box: full side lengths. Sphere: (r, 0, 0). Cylinder: (r, length, 0),
  /// its axis along z of its frame. Mesh: unused.
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  std::string meshPath;  ///< absolute, meshes only
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
  PoseSpec pose;     ///< the shape's frame in the world
  std::string name;  ///< empty if the file gave none
};

/// One factor of a declared space such as "SE3xR4".
struct SpaceFactor {
  enum class Kind { R, SO2, SO3, SE2, SE3 };
  Kind kind{Kind::R};
  int dimension{0};  ///< of the manifold: n for R^n, 1/3/3/6 for SO2/SO3/SE2/SE3

  bool operator==(const SpaceFactor& o) const { return kind == o.kind && dimension == o.dimension; }
};

/// One level M_k of the quotient-space decomposition: which nested robot
/// plans on it.
struct LevelSpec {
  enum class Kind {
    Urdf,    ///< a robot of its own (urdf) on a declared space, as in the paper
    Subset,  ///< the base plus some of the full robot's joints
    Sphere,  ///< a sphere (floating base) or disk (planar base) at a point of one link
    Full     ///< the full robot; always the last level
  };
  Kind kind{Kind::Full};
  std::string name;             ///< empty if the file gave none
  std::optional<double> delta;  ///< overrides the problem's clearance inflation

  // Kind::Urdf
  std::string urdf;                       ///< absolute
  std::string space;                      ///< as written, e.g. "SE3xR4"
  std::vector<SpaceFactor> spaceFactors;  ///< `space` parsed, in order

  // Kind::Subset: either the first `firstJoints` dofs (in URDF dof order,
  // the base not counted) or the named joints.
  int firstJoints{0};
  std::vector<std::string> joints;

  // Kind::Sphere
  bool disk{false};              ///< written `disk` (planar base)
  std::optional<double> radius;  ///< absent: the builder chooses one that fits inside
  std::string link;              ///< empty: the root link
  Eigen::Vector3d offset{Eigen::Vector3d::Zero()};  ///< centre in the link frame
};

/// The axis-aligned box that the base position is sampled in.
struct BoundsSpec {
  Eigen::Vector3d min{Eigen::Vector3d::Zero()};
  Eigen::Vector3d max{Eigen::Vector3d::Zero()};  ///< planar bases ignore z
};

struct RobotSpec {
  std::string urdf;  ///< absolute; empty for a .cfg problem (see ProblemSpec::robotMesh)
  std::string srdf;  ///< absolute; empty if none
  robot::BaseType base{robot::BaseType::Fixed};
  std::optional<BoundsSpec> bounds;  ///< absent: the builder derives them
  /// Folders searched for `package://NAME/...` URIs (the rules are those of
  /// robot::PackagePath). Absolute, in the order given.
  std::vector<std::string> packagePath;
};

/// A configuration of the full robot.
struct StateSpec {
  bool hasBase{false};  ///< false for a fixed base
  /// Planar bases: xyz = (x, y, 0) and a rotation of theta about z.
  PoseSpec base;
  std::map<std::string, double> joints;  ///< joint name -> value (rad or m)
};

struct PlannerSpec {
  std::string name{"qmp"};
  double timeLimit{10.0};  ///< seconds
  std::optional<std::uint64_t> seed;
  std::optional<double> motionResolution;  ///< metres of robot-point displacement
  /// Planner-specific settings, passed on as strings (OMPL's ParamSet way).
  std::map<std::string, std::string> parameters;
};

struct BenchmarkSpec {
  double timeLimit{10.0};   ///< seconds per run
  double memLimit{4096.0};  ///< megabytes per run
  unsigned runCount{10};
  std::vector<std::string> planners;  ///< qmp planner names
};

struct ProblemSpec {
  std::string sourcePath;  ///< the problem file, as given
  std::string name;        ///< defaults to the file's stem
  RobotSpec robot;
  bool autoLevels{true};  ///< `levels: auto` or no levels given
  /// Coarse to fine; empty when autoLevels, else ends with a Full level.
  std::vector<LevelSpec> levels;
  std::vector<ShapeSpec> world;
  std::string worldUrdf;  ///< absolute; empty if none
  StateSpec start, goal;
  PlannerSpec planner;
  std::optional<BenchmarkSpec> benchmark;

  bool fromCfg{false};    ///< read from an OMPL.app .cfg
  std::string robotMesh;  ///< .cfg only: the robot is this one rigid mesh (absolute)
  bool is2d{false};       ///< .cfg only: an SE(2) problem
  /// Things in the file that were read but not used, one line each (for
  /// the caller to log); never errors.
  std::vector<std::string> notices;
};

}  // namespace qmp::problem
