/// @file
/// @brief Path certification: every state and every segment of a path of
/// the full robot re-checked with a DisplacementMotionValidator at a fine
/// resolution (metres of the largest robot-point displacement).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "qmp/problem/problem.h"

namespace qmp::problem {

/// `fine` is a SpaceInformation of the full robot's space whose motion
/// validator is a collision::DisplacementMotionValidator at the
/// certificate's resolution (its own checker, so certification never
/// shares scratch with planning). The certifier checks the stop condition
/// it is given before each segment, and arms the validator's motion stop
/// with it (spaces/motion_stop.h), so that one long segment ends at the
/// stop too.
Certifier makeCertifier(ompl::base::SpaceInformationPtr fine);

/// The walk every certifier makes along a path: the first state, then each
/// segment in order, looking at `stop` before each and after one that
/// fails (a check that the stop cut short counts as stopped, not as a
/// collision). `segmentValid(a, b,
/// checks, failure)` adds its checks and, for a segment that fails, says
/// how ("collides at fraction 0.4 of its length"). The caller sets the
/// resolution.
using SegmentCheck = std::function<bool(const ompl::base::State* a, const ompl::base::State* b,
                                        std::size_t& checks, std::string& failure)>;
Certificate walkPath(const ompl::geometric::PathGeometric& path, const Certifier::Stop& stop,
                     const std::function<bool(const ompl::base::State*)>& stateValid,
                     const SegmentCheck& segmentValid);

}  // namespace qmp::problem
