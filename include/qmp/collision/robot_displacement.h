/// @file
/// @brief An upper bound on how far any collision point of a robot moves
/// between two configurations, for DisplacementMotionValidator.
///
/// The rule. Along the interpolated motion (base translation linear, base
/// rotation along the shortest arc, each dof linear), a point x of link L
/// moves with velocity v_base + w_base x (x - t_base) + sum_j qdot_j u_j(x),
/// where u_j(x) is w_j x (x - axis point) for a revolute joint j above L
/// and the unit axis for a prismatic one. Integrating the norms gives
///
///   D = ||dt_base|| + R_base * angle(dR_base) + sum_d |dq_d| * r_d,
///
/// where R_base bounds the distance of every collision point from the root
/// link's origin over all configurations, and r_d (the dof's reach) bounds,
/// over all configurations, the distance of every collision point below the
/// dof's joint from that joint's axis line (revolute), or is 1 (prismatic).
/// A dof that drives mimic joints moves a point through every one of its
/// joints above that point, so r_d is the largest sum, over a chain of the
/// dof's joints on one root path, of |multiplier| times each joint's reach
/// (joints on separate branches do not add up).
/// D bounds the path length of every point, not only its displacement, so
/// it also bounds every sub-motion, as the validator's steps require.
///
/// How the reaches are computed (conservative, not absurd): the links
/// rigidly attached to joint j (its child and everything below it through
/// fixed joints) turn about j's axis, so their exact largest distance from
/// the axis line is used. Below the next moving joint k, the point's
/// distance is at most the distance of k's origin from j's axis, plus the
/// subtree radius of k's child: the largest distance of any collision point
/// of that subtree from the child's origin, over all configurations, which
/// is computed recursively as the larger of the link's own bounding radius
/// and, for each child joint, |joint offset| + its prismatic travel + the
/// child's subtree radius. Only active links' shapes count, so a nested
/// robot's lower levels get smaller bounds. Continuous joints are bounded
/// by |q2 - q1| as given, which is at least the angle actually travelled.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "qmp/collision/robot_geometry.h"
#include "qmp/robot/model.h"

namespace qmp::collision {

struct RobotReach {
  /// Largest distance of any active collision point from the root link
  /// origin, over all configurations (metres).
  double baseRadius{0.0};
  /// Per dof, in q order: metres per radian (revolute) or per metre
  /// (prismatic) that any active collision point can move.
  std::vector<double> dofReach;
};

/// Reaches of `model` with the shapes of `geometry`, counting only the links
/// in `activeLinks` (empty: all links). Joint limits bound prismatic travel.
RobotReach computeReach(const robot::Model& model, const RobotGeometry& geometry,
                        const std::vector<bool>& activeLinks = {});

/// D of the file comment, with the base motion given as its translation
/// length and rotation angle (radians). q1, q2: reach.dofReach.size() values.
double maxDisplacement(const RobotReach& reach, double baseTranslation, double baseRotation,
                       const double* q1, const double* q2);

/// The base part of D: ||dt_base|| + R_base * angle(dR_base).
double baseDisplacement(const RobotReach& reach, const Eigen::Isometry3d& base1,
                        const Eigen::Isometry3d& base2);

/// D of the file comment between two (base pose, q) configurations.
double maxDisplacement(const RobotReach& reach, const Eigen::Isometry3d& base1, const double* q1,
                       const Eigen::Isometry3d& base2, const double* q2);

}  // namespace qmp::collision
