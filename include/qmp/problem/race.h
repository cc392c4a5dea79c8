/// @file
/// @brief One query raced by several planners on independent copies of a
/// problem: the first certified path wins and the others are stopped.
///
/// A problem's checkers keep scratch space, so no two racers share one:
/// racer 0 plans on the problem given, racer i > 0 on a copy built by the
/// caller's ProblemSource (load() or buildProblem() again). Racer i is
/// seeded with seed + i, where seed is the request's, else the problem
/// file's, else ompl::RNG::getSeed(); each racer alone repeats, but which
/// one wins depends on timing, so a race is not reproducible byte for byte.
#pragma once

#include <functional>

#include "qmp/problem/plan.h"
#include "qmp/problem/problem.h"

namespace qmp::problem {

/// Builds a new, independent copy of the problem (its own checkers).
using ProblemSource = std::function<Problem()>;

/// Runs request.threads racers (1: plain plan()) of request.planner, each
/// with the request's time limit, started together once the copies are
/// built. Returns the first solved and certified result (its `winner` is
/// the racer's index and `seed` its seed), else racer 0's result; `threads`
/// says how many raced. The seeds only change QMP's RNG and the
/// simplifier's; the other planners draw from ompl::RNG.
/// @throws InputError as plan() does, or if threads > 1 without a source.
PlanResult planRace(const Problem& problem, const ProblemSource& source,
                    const PlanRequest& request);

}  // namespace qmp::problem
