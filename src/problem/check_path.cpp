#include "qmp/problem/check_path.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include <ompl/base/ScopedState.h>
#include <nlohmann/json.hpp>

#include "qmp/collision/motion_validator.h"
#include "qmp/error.h"

namespace qmp::problem {
namespace ob = ompl::base;

namespace {

/// More checks than this for one segment means the step is far too small
/// for the motion; the check stops there rather than run for hours.
constexpr double kMaxChecksPerSegment = 1e8;

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// Why `state` cannot be on a path, or empty.
std::string stateFault(const ob::SpaceInformation& si, const ob::State* state) {
  if (!si.satisfiesBounds(state)) return "out of the bounds";
  if (!si.isValid(state)) return "in collision";
  return {};
}

/// Turns the waypoints into states of `si`.
std::vector<ob::ScopedState<>> toStates(const ob::SpaceInformationPtr& si,
                                        const std::vector<std::vector<double>>& waypoints) {
  std::vector<ob::ScopedState<>> states;
  states.reserve(waypoints.size());
  for (const auto& w : waypoints) {
    ob::ScopedState<> s(si);
    si->getStateSpace()->copyFromReals(s.get(), w);
    states.push_back(std::move(s));
  }
  return states;
}

/// The number of intervals that segment a -> b is cut into.
double intervals(const ob::SpaceInformation& si,
                 const collision::DisplacementMotionValidator* validator, double step,
                 const ob::State* a, const ob::State* b) {
  // The validator's step count n = ceil(D / resolution) gives the upper
  // bound n * resolution on the displacement D.
  const double extent =
      validator ? validator->steps(a, b) * validator->resolution() : si.distance(a, b);
  return std::max(1.0, std::ceil(extent / step));
}

/// Checks segment i of `states`, its end state first (a waypoint moved
/// into an obstacle is named as such), then the states between; false
/// with `check` telling why if one fails.
bool checkSegment(const ob::SpaceInformation& si,
                  const collision::DisplacementMotionValidator* validator,
                  const std::vector<ob::ScopedState<>>& states, std::size_t i, ob::State* between,
                  PathCheck& check) {
  const ob::State *a = states[i].get(), *b = states[i + 1].get();
  const double n = intervals(si, validator, check.step, a, b);
  const std::string segment = "segment " + std::to_string(i) + " (state " + std::to_string(i) +
                              " -> " + std::to_string(i + 1) + ")";
  check.segment = static_cast<int>(i);
  if (n > kMaxChecksPerSegment) {
    check.reason = segment + " needs more than " + number(kMaxChecksPerSegment) +
                   " checks at this step; give a larger --step";
    return false;
  }
  ++check.checks;
  if (const std::string why = stateFault(si, b); !why.empty()) {
    check.state = static_cast<int>(i + 1);
    check.reason = segment + ": state " + std::to_string(i + 1) + " is " + why;
    return false;
  }
  for (double k = 1.0; k < n; k += 1.0) {
    si.getStateSpace()->interpolate(a, b, k / n, between);
    ++check.checks;
    if (const std::string why = stateFault(si, between); !why.empty()) {
      check.reason = segment + " is " + why + " at fraction " + number(k / n) + " of its length";
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<std::vector<double>> readSavedPath(const std::string& path, std::size_t dimension) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory");
  if (!in) throw InputError(path + ": cannot read the path file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object() || !doc.contains("waypoints"))
    throw InputError(path + ": waypoints: missing (expected a result written by 'qmp plan')");
  const nlohmann::json& list = doc["waypoints"];
  if (!list.is_array() || list.empty())
    throw InputError(path + ": waypoints: expected a non-empty list of waypoints");
  std::vector<std::vector<double>> waypoints;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = path + ": waypoints[" + std::to_string(i) + "]";
    const nlohmann::json& w = list[i];
    if (!w.is_array() || w.size() != dimension)
      throw InputError(field + ": expected a list of " + std::to_string(dimension) + " numbers");
    std::vector<double> reals;
    for (const nlohmann::json& x : w) {
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        throw InputError(field + ": expected a list of " + std::to_string(dimension) +
                         " finite numbers");
      reals.push_back(x.get<double>());
    }
    waypoints.push_back(std::move(reals));
  }
  return waypoints;
}

PathCheck checkPath(const Problem& problem, const std::vector<std::vector<double>>& waypoints,
                    std::optional<double> step) {
  if (step && !(*step > 0.0 && std::isfinite(*step)))
    throw InputError("--step: expected a positive number of metres, got " + number(*step));
  PathCheck check;
  // The certificate's space has a checker of its own; its motion validator
  // is asked for the displacement bound only, never to check a motion.
  const ob::SpaceInformationPtr si = problem.certificateSi ? problem.certificateSi : problem.full();
  const auto validator = std::dynamic_pointer_cast<const collision::DisplacementMotionValidator>(
      si->getMotionValidator());
  check.metric = validator != nullptr;
  check.step = step ? *step
                    : (validator ? validator->resolution()
                                 : si->getStateSpace()->getLongestValidSegmentLength());
  if (waypoints.empty()) {
    check.reason = "the path has no waypoints";
    return check;
  }
  const std::vector<ob::ScopedState<>> states = toStates(si, waypoints);
  ob::ScopedState<> start(si), goal(si);
  si->getStateSpace()->copyFromReals(start.get(), problem.start);
  si->getStateSpace()->copyFromReals(goal.get(), problem.goal);
  // Bounds first: OMPL's distance and interpolation assert unit quaternions.
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (!si->satisfiesBounds(states[i].get())) {
      check.state = static_cast<int>(i);
      check.reason = "state " + std::to_string(i) +
                     " is out of the bounds (or has a rotation that is not a unit quaternion)";
      return check;
    }
  }
  if (const double d = si->distance(states.front().get(), start.get());
      !(d <= kEndpointTolerance)) {
    check.reason = "the first waypoint is not the problem's start (distance " + number(d) + " > " +
                   number(kEndpointTolerance) + ")";
    check.state = 0;
    return check;
  }
  if (const double d = si->distance(states.back().get(), goal.get()); !(d <= kEndpointTolerance)) {
    check.state = static_cast<int>(states.size()) - 1;
    check.reason = "the last waypoint (state " + std::to_string(check.state) +
                   ") is not the problem's goal (distance " + number(d) + " > " +
                   number(kEndpointTolerance) + ")";
    return check;
  }
  ++check.checks;
  if (const std::string why = stateFault(*si, states.front().get()); !why.empty()) {
    check.state = 0;
    check.reason = "state 0 (the start) is " + why;
    return check;
  }
  ob::ScopedState<> between(si);
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    if (!checkSegment(*si, validator.get(), states, i, between.get(), check)) return check;
  }
  check.segment = -1;
  check.valid = true;
  return check;
}

}  // namespace qmp::problem
