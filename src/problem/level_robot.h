// The nested robot of one level, as the problem layer wires it: how the
// level's OMPL state maps to a robot configuration, which geometry it
// checks, and its OMPL validity checker and displacement bound.
// Private to problem/.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <Eigen/Geometry>

#include "qmp/collision/motion_validator.h"
#include "qmp/collision/per_thread.h"
#include "qmp/collision/robot_checker.h"
#include "qmp/collision/robot_displacement.h"
#include "qmp/collision/world.h"
#include "qmp/robot/model.h"

namespace qmp::problem::detail {

/// How a level's state maps to (base pose, q of the model).
struct LevelLayout {
  enum class Base { Fixed, R2, R3, SE2, SE3 };
  Base base{Base::Fixed};
  std::vector<int> dofs;  ///< model dof of each R^m coordinate, in level order
  std::size_t modelDofs{0};
  std::vector<double> rest;  ///< q of the dofs the level leaves out
  /// R2/R3 (sphere) levels: the body point (root-link frame) whose position
  /// the state is (spaces::BodyPointSpace when not zero).
  Eigen::Vector3d bodyPoint{Eigen::Vector3d::Zero()};

  bool hasJoints() const { return !dofs.empty(); }
  bool compound() const { return (base == Base::SE2 || base == Base::SE3) && hasJoints(); }
};

/// The base pose of state `s` (identity for a fixed base).
Eigen::Isometry3d basePose(const LevelLayout& layout, const ompl::base::State* s);

/// Writes the base pose and q (size layout.modelDofs) of state `s`.
void toConfiguration(const LevelLayout& layout, const ompl::base::State* s, Eigen::Isometry3d& base,
                     double* q);

/// The space of a level: R^m (fixed), R2/R3, SE2/SE3, or SE2xR^m/SE3xR^m.
ompl::base::StateSpacePtr makeLevelSpace(const LevelLayout& layout, const robot::Model& model,
                                         const Eigen::Vector3d& lower,
                                         const Eigen::Vector3d& upper);

/// The nested robot: either a sphere at the base origin, or a robot (the
/// full model restricted to active links, or a URDF of its own).
struct LevelRobot {
  std::string description;
  LevelLayout layout;
  double sphereRadius{0.0};  ///< > 0: a sphere level
  std::shared_ptr<const collision::RobotCollisionChecker> checker;
  std::shared_ptr<const collision::World> world;
  collision::RobotReach reach;
  double thinnest{0.0};  ///< of the nested robot's geometry

  bool isSphere() const { return sphereRadius > 0.0; }
};

/// Bounds + collision of one level. Safe to call from several threads at
/// once (OMPL's parallel planners share one checker): it shares the const
/// collision checker, model, geometry and world, and keeps the
/// configuration and the checker's poses in a per-thread scratch.
class LevelValidityChecker : public ompl::base::StateValidityChecker {
 public:
  LevelValidityChecker(const ompl::base::SpaceInformationPtr& si, const LevelRobot& robot);
  bool isValid(const ompl::base::State* state) const override;
  /// The contacts at `state`, for error messages.
  std::vector<collision::Contact> contacts(const ompl::base::State* state) const;

 private:
  LevelLayout layout_;
  double sphereRadius_;
  std::shared_ptr<const collision::World> world_;
  collision::Shape sphere_;
  std::shared_ptr<const collision::RobotCollisionChecker> checker_;
  struct Scratch {
    Eigen::Isometry3d base;
    std::vector<double> q;
    std::unique_ptr<collision::RobotCollisionChecker::Scratch> poses;  ///< robot levels only
  };
  collision::PerThread<Scratch> scratch_;
};

/// The displacement bound of a level (see robot_displacement.h). It reads
/// both states in place and keeps no scratch, so it is safe to call from
/// several threads at once.
collision::DisplacementBound makeDisplacementBound(const LevelRobot& robot);

/// Sets the checker and a DisplacementMotionValidator at `resolution`.
void wireLevel(const ompl::base::SpaceInformationPtr& si, const LevelRobot& robot,
               double resolution);

}  // namespace qmp::problem::detail
