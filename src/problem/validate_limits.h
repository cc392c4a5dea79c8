// Limits on a problem's bounds and motion resolution, so that no motion
// check can take absurdly long. Private to problem/.
//
// The rules (each failure is one InputError line naming the file and field):
// - Every base bound (robot.bounds, an OMPL.app .cfg's [problem] volume, or
//   the bounds derived from the world, start and goal when neither is given)
//   is a finite number of magnitude at most kMaxCoordinate (1e6 m).
// - On every level, the longest motion within the bounds, measured as the
//   displacement bound of robot_displacement.h (the box diagonal, plus the
//   base radius times pi for a rotating base, plus each dof's reach times
//   its range), needs at most DisplacementMotionValidator::kMaxChecksPerMotion
//   (1e6) checks at the level's motion resolution. The field named is
//   planner.motion_resolution when it is given, else the bounds (or the
//   robot's joint limits, when they make the motion long).
// - A motion_resolution given in the file is at most that longest motion:
//   a longer one would check no state between a motion's ends (and every
//   path would fail the certificate's re-check).
#pragma once

#include <Eigen/Core>

#include "level_robot.h"
#include "qmp/problem/spec.h"
#include "qmp/robot/model.h"

namespace qmp::problem::detail {

/// Largest magnitude of a base bound, metres (or the scene's units).
constexpr double kMaxCoordinate = 1e6;

/// Checks the base box. @throws InputError naming the bounds' field.
void checkBaseBounds(const ProblemSpec& spec, const Eigen::Vector3d& lower,
                     const Eigen::Vector3d& upper);

/// The longest motion of `robot` within the bounds (metres): see the rules.
double longestMotion(const LevelRobot& robot, const robot::Model& model,
                     const Eigen::Vector3d& lower, const Eigen::Vector3d& upper);

/// Checks that level `index` (named `name`) checks its longest motion in at
/// most kMaxChecksPerMotion steps at `resolution`. @throws InputError.
void checkMotionLimits(const ProblemSpec& spec, std::size_t index, const std::string& name,
                       const LevelRobot& robot, const robot::Model& model,
                       const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                       double resolution);

}  // namespace qmp::problem::detail
