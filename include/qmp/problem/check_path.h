/// @file
/// @brief An independent re-check of a saved path against its problem.
///
/// `qmp check` reads the waypoints that `qmp plan` saved and checks them
/// again without the planner or the certificate's code path: the first and
/// last waypoints must be the problem's start and goal (within
/// kEndpointTolerance, in the full space's distance), every waypoint must be
/// inside the bounds and valid, and every segment is sampled at evenly
/// spaced states no more than `step` metres of robot-point displacement
/// apart, each of them checked for bounds and validity.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "qmp/problem/problem.h"

namespace qmp::problem {

/// How far (in the full space's distance: metres and radians) the first and
/// last waypoints may be from the problem's start and goal. The JSON holds
/// doubles in round-trip precision, so a saved path matches exactly.
constexpr double kEndpointTolerance = 1e-6;

struct PathCheck {
  bool valid{false};
  std::string reason;     ///< empty when valid: what failed, naming the segment or state
  int segment{-1};        ///< the first failing segment (state i -> i + 1), -1 if none
  int state{-1};          ///< the failing waypoint, when a waypoint itself fails
  double step{0.0};       ///< the step used (metres of displacement, or space distance)
  bool metric{false};     ///< `step` is in metres of robot-point displacement
  std::size_t checks{0};  ///< states checked
};

/// The `waypoints` of a result written by `qmp plan`, each with `dimension`
/// numbers (the full robot's coordinates).
/// @throws InputError naming `path` for unreadable or malformed JSON, a
/// missing or empty `waypoints`, or a waypoint of the wrong size.
std::vector<std::vector<double>> readSavedPath(const std::string& path, std::size_t dimension);

/// Checks `waypoints` (full-robot coordinates in the order of
/// Problem::start) against `problem`. `step`: the largest displacement of
/// any robot point between two checked states, in metres; unset: the
/// problem's certification step. Problems without a displacement bound (the
/// built-ins' spaces) sample segments at `step` in the space's distance
/// (unset: its longest valid segment length).
/// @throws InputError for a step that is not positive.
PathCheck checkPath(const Problem& problem, const std::vector<std::vector<double>>& waypoints,
                    std::optional<double> step = std::nullopt);

}  // namespace qmp::problem
