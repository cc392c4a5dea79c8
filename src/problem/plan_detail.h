// What plan(), planQueries() and planRace() share: one query run with a
// planner that may be kept between queries and a stop asked from outside.
#pragma once

#include <functional>

#include <ompl/base/Planner.h>

#include "qmp/problem/plan.h"

namespace qmp::problem::detail {

/// plan() on `problem` (whose start and goal are the query's). A null
/// `planner` is made from the request and left in it; a planner given is
/// clearQuery()'d first (QMP and PRM keep their roadmaps; OMPL's default
/// clears everything). `cancel`, if set, stops planning, certification and
/// simplification as the time limit does once it returns true.
PlanResult planWith(const Problem& problem, const PlanRequest& request,
                    ompl::base::PlannerPtr& planner, const std::function<bool()>& cancel);

}  // namespace qmp::problem::detail
