/// @file
/// @brief `qmp plan --roadmap`: each level's roadmap written into the plan's
/// result, in the form the viewer reads (see scene.h):
/// `levels[k].roadmap = {vertices: [[reals of the full robot]...],
/// edges: [[i, j]...], path: [vertex indices from start to goal]}`.
///
/// QMP's PlannerData holds every level's vertices lifted to the full robot
/// (fibres from the start), tagged with their level from 1, with each
/// level's start and goal as its vertices 0 and 1. Other planners but QRRT
/// (whose states are not the full robot's) give one roadmap, for their one
/// level. A level's path is the shortest one between its start and goal.
#pragma once

#include <ompl/base/Planner.h>
#include <nlohmann/json.hpp>

#include "qmp/problem/problem.h"

namespace qmp::view {

/// Adds a `roadmap` to each entry of `result["levels"]` that a roadmap is
/// known for. Returns false, and adds nothing, for QRRT.
bool addRoadmaps(nlohmann::ordered_json& result, const ompl::base::Planner& planner,
                 const problem::Problem& problem);

}  // namespace qmp::view
