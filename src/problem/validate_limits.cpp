#include "validate_limits.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <boost/math/constants/constants.hpp>

#include "qmp/collision/motion_validator.h"
#include "qmp/error.h"

namespace qmp::problem::detail {
namespace {

std::string fileOf(const ProblemSpec& spec) {
  return std::filesystem::path(spec.sourcePath).filename().string();
}

[[noreturn]] void fail(const ProblemSpec& spec, const std::string& field, const std::string& what) {
  throw InputError(fileOf(spec) + ": " + field + ": " + what);
}

std::string boundsField(const ProblemSpec& spec) {
  if (spec.robot.bounds) return spec.fromCfg ? "[problem] volume" : "robot.bounds";
  return "world";  // the bounds were derived from the obstacles, start and goal
}

int baseAxes(const ProblemSpec& spec) {
  switch (spec.robot.base) {
    case robot::BaseType::Fixed:
      return 0;
    case robot::BaseType::Planar:
      return 2;
    case robot::BaseType::Floating:
      return 3;
  }
  return 3;
}

double baseDiagonal(const LevelLayout& layout, const Eigen::Vector3d& lower,
                    const Eigen::Vector3d& upper) {
  switch (layout.base) {
    case LevelLayout::Base::Fixed:
      return 0.0;
    case LevelLayout::Base::R2:
    case LevelLayout::Base::SE2:
      return (upper - lower).head<2>().norm();
    case LevelLayout::Base::R3:
    case LevelLayout::Base::SE3:
      return (upper - lower).norm();
  }
  return 0.0;
}

double jointMotion(const LevelRobot& robot, const robot::Model& model) {
  double d = 0.0;
  for (const int dof : robot.layout.dofs) {
    const robot::Joint& j = model.joints[model.dofJoints[static_cast<std::size_t>(dof)]];
    d += robot.reach.dofReach[static_cast<std::size_t>(dof)] * (j.upper - j.lower);
  }
  return d;
}

}  // namespace

void checkBaseBounds(const ProblemSpec& spec, const Eigen::Vector3d& lower,
                     const Eigen::Vector3d& upper) {
  for (int i = 0; i < baseAxes(spec); ++i) {
    for (const double x : {lower[i], upper[i]}) {
      if (std::isfinite(x) && std::abs(x) <= kMaxCoordinate) continue;
      std::ostringstream msg;
      msg << "the base bound " << x << " on axis "
          << "xyz"[i] << " is not a finite number of magnitude at most " << kMaxCoordinate;
      if (!spec.robot.bounds) msg << " (robot.bounds is absent, so the bounds span the world)";
      fail(spec, boundsField(spec), msg.str());
    }
  }
}

double longestMotion(const LevelRobot& robot, const robot::Model& model,
                     const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
  constexpr double pi = boost::math::constants::pi<double>();
  double d = baseDiagonal(robot.layout, lower, upper);
  if (robot.isSphere()) return d;
  const bool rotates =
      robot.layout.base == LevelLayout::Base::SE2 || robot.layout.base == LevelLayout::Base::SE3;
  if (rotates) d += robot.reach.baseRadius * pi;
  return d + jointMotion(robot, model);
}

void checkMotionLimits(const ProblemSpec& spec, std::size_t index, const std::string& name,
                       const LevelRobot& robot, const robot::Model& model,
                       const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                       double resolution) {
  constexpr double kMax = collision::DisplacementMotionValidator::kMaxChecksPerMotion;
  const double longest = longestMotion(robot, model, lower, upper);
  if (spec.planner.motionResolution && longest > 0.0 && resolution > longest) {
    std::ostringstream msg;
    msg << "level " << index + 1 << " (" << name << "): the motion resolution of " << resolution
        << " m is longer than the level's longest motion within the bounds (" << longest
        << " m), so no state between a motion's ends would ever be checked";
    fail(spec, spec.fromCfg ? "motion resolution" : "planner.motion_resolution", msg.str());
  }
  const double checks = longest / resolution;
  if (checks <= kMax) return;  // false for NaN: reported below
  std::string field = boundsField(spec);
  if (spec.planner.motionResolution) {
    field = spec.fromCfg ? "motion resolution" : "planner.motion_resolution";
  } else if (!robot.isSphere() &&
             jointMotion(robot, model) > baseDiagonal(robot.layout, lower, upper)) {
    field = spec.fromCfg ? "robot" : "robot.urdf";  // the joint limits make the motion long
  }
  std::ostringstream msg;
  msg << "level " << index + 1 << " (" << name << "): its longest motion within the bounds moves "
      << "a robot point up to " << longest << " m, which needs " << checks
      << " collision checks at the motion resolution of " << resolution << " m, more than the "
      << kMax << " one motion may take";
  fail(spec, field, msg.str());
}

}  // namespace qmp::problem::detail
