/// @file
/// @brief Parts of a robot model, for building nested robots: which dofs a
/// chain or a name list selects, which links move with those dofs only, and
/// how far a point of the robot can move when the dofs change.
///
/// Displacement rule. Let r_j = jointReach(...)[j]. When q moves along a
/// straight segment by dq (each revolute angle by dq_j along the segment),
/// no point of the links' geometry moves more than
///     R_base * |base rotation angle| + |base translation| + sum_j |dq_j| * r_j,
/// where R_base = rootReach(...) and the base terms apply only to a moving base.
/// Why: a point p below a revolute joint k moves with speed |dv_k| * dist(p,
/// axis_k); dist(p, axis_k) <= |p - o_k| (o_k, the joint frame origin, lies on
/// the axis), and |p - o_k| is bounded, for every configuration, by the sum
/// of the lengths of the joint origins between k and p's link, plus the
/// largest travel of each prismatic joint in between, plus the radius of p's
/// link. A prismatic joint moves p by |dv_k| exactly. A mimic joint moves by
/// |multiplier| * |dq_master|, so its term is added to its master's r_j
/// (summed when master and mimic are on the same path).
#pragma once

#include <string>
#include <vector>

#include "qmp/robot/model.h"

namespace qmp::robot {

/// Joint indices on the path from `baseLink` down to `tipLink`, base side
/// first, fixed joints included. @throws qmp::InputError if a link is
/// unknown or `baseLink` is not an ancestor of (or equal to) `tipLink`.
std::vector<int> jointsOfChain(const Model& model, const std::string& baseLink,
                               const std::string& tipLink);
/// Same, from the root link.
std::vector<int> jointsOfChain(const Model& model, const std::string& tipLink);

/// The dofs of the given joints, in the given order; fixed and mimic joints
/// are skipped.
std::vector<int> dofsOf(const Model& model, const std::vector<int>& joints);

/// The dofs of the named joints, in the given order. @throws qmp::InputError
/// naming the joint if it is unknown, fixed, a mimic, or listed twice.
std::vector<int> dofsOfJoints(const Model& model, const std::vector<std::string>& jointNames);

/// Dofs 0 .. n-1, i.e. the first n in the URDF dof order (a depth-first walk
/// from the root). @throws qmp::InputError if n < 0 or n > dofCount().
std::vector<int> firstDofs(const Model& model, int n);

/// For each link: true iff every movable joint on its path to the root is
/// driven by one of `dofs` (fixed joints are fine; a mimic joint counts as
/// its master's dof). These are the links a nested robot made of `dofs` owns.
std::vector<bool> linksDependingOnlyOn(const Model& model, const std::vector<int>& dofs);

/// r_j of the displacement rule, one per dof. `linkRadius[i]` is the radius,
/// around link i's origin, of a ball that holds link i's collision geometry;
/// a negative radius leaves the link out (e.g. links that a nested robot
/// does not own). r_j is in metres per radian for revolute/continuous dofs
/// and 1 for prismatic dofs (times |multiplier| through mimics).
/// @throws std::invalid_argument if linkRadius.size() != links.size().
std::vector<double> jointReach(const Model& model, const std::vector<double>& linkRadius);

/// Largest distance from the root link's origin of any point of the links
/// kept by `linkRadius` (same convention as jointReach), for every
/// configuration: the lever arm of a rotating base.
double rootReach(const Model& model, const std::vector<double>& linkRadius);

}  // namespace qmp::robot
