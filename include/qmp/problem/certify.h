/// @file
/// @brief Path certification: every state and every segment of a path of
/// the full robot re-checked with a DisplacementMotionValidator at a fine
/// resolution (metres of the largest robot-point displacement).
#pragma once

#include <functional>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "qmp/problem/problem.h"

namespace qmp::problem {

/// `fine` is a SpaceInformation of the full robot's space whose motion
/// validator is a collision::DisplacementMotionValidator at the
/// certificate's resolution (its own checker, so certification never
/// shares scratch with planning). The certifier checks the stop condition
/// it is given before each segment.
Certifier makeCertifier(ompl::base::SpaceInformationPtr fine);

}  // namespace qmp::problem
