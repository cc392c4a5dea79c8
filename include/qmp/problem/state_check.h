/// @file
/// @brief The one check that a start or goal can be planned from: inside
/// the bounds of its space and collision-free.
///
/// The problem builder (a file's start and goal) and the plan pipeline
/// (any problem's, built-ins included) both use it, so that a state is
/// rejected in the same words wherever it is checked.
#pragma once

#include <string>

#include <ompl/base/SpaceInformation.h>

namespace qmp::problem {

/// Why `state` of `si` cannot be planned from or to, or empty if it can:
/// "outside the bounds of the base or the joint limits", or "in collision"
/// followed, for the checkers of problem files, by the first contact and
/// how many more there are ("in collision: link 'lower' touches obstacle
/// 'post' (and 2 more)").
std::string stateProblem(const ompl::base::SpaceInformation& si, const ompl::base::State* state);

}  // namespace qmp::problem
