#include "params.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include <ompl/util/String.h>

#include "qmp/error.h"

namespace qmp::planners {
namespace ob = ompl::base;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Calls f(name, field, lo, hi) for every numeric field of `s` (a
/// QMPSettings or a const one): the one table of names and ranges.
template <typename S, typename F>
void forEachNumber(S& s, F&& f) {
  f("nearest_neighbors", s.nearestNeighbors, 1u, 10000u);
  f("candidate_factor", s.candidateFactor, 1u, 100u);
  f("path_bias", s.pathBias, 0.0, 1.0);
  f("path_bias_decay", s.pathBiasDecay, 1.0, kInf);
  f("epsilon", s.epsilon, 1e-6, 1e3);
  f("side_step_tries", s.sideStepTries, 0u, 1000u);
  f("side_step_radius", s.sideStepRadius, 0.0, 1e3);
  f("side_step_points", s.maxSideStepPoints, 0u, 1000u);
  f("restriction_share", s.restriction.share, 0.0, 1.0);
  f("restriction_decay", s.restriction.decay, 1.0, kInf);
  f("restriction_tube", s.restriction.tube, 0.0, 1e9);
  f("restriction_widen", s.restriction.widen, 0u, 1000000000u);
  f("restriction_max_doublings", s.restriction.maxDoublings, 0u, 30u);
  f("restriction_approximate_nn", s.restriction.approximateNN, 0.0, 1.0);
  f("restriction_range", s.restrictionRange, 1e-6, 1.0);
  f("solved_level_weight", s.solvedLevelWeight, 1e-6, 1e6);
  f("path_refresh", s.pathRefreshInterval, 1u, 1000000000u);
  f("goal_samples", s.goalSamples, 1u, 10000u);
}

std::string format(double v) { return std::isinf(v) ? std::string("inf") : ompl::toString(v); }
std::string format(unsigned v) { return std::to_string(v); }

template <typename T>
std::string rangeText(T lo, T hi) {
  return "[" + format(lo) + ", " + format(hi) + "]";
}

[[noreturn]] void fail(const std::string& name, const std::string& text, const std::string& why) {
  throw InputError("parameter '" + name + "': '" + text + "' " + why);
}

/// Parses all of `text` as a T in [lo, hi]; throws InputError otherwise.
template <typename T>
T parseNumber(const std::string& name, const std::string& text, T lo, T hi) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  if constexpr (std::is_floating_point_v<T>) {
    const double v = std::strtod(begin, &end);
    if (text.empty() || *end != '\0' || errno == ERANGE) fail(name, text, "is not a number");
    if (!(v >= lo && v <= hi)) fail(name, text, "is outside its range " + rangeText(lo, hi));
    return v;
  } else {
    const long long v = std::strtoll(begin, &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE) fail(name, text, "is not an integer");
    if (v < static_cast<long long>(lo) || v > static_cast<long long>(hi))
      fail(name, text, "is outside its range " + rangeText(lo, hi));
    return static_cast<T>(v);
  }
}

bool parseBool(const std::string& name, const std::string& text) {
  if (text == "1" || text == "true") return true;
  if (text == "0" || text == "false") return false;
  fail(name, text, "is not a boolean (0, 1, true, false)");
}

/// A parameter whose setter may throw InputError (OMPL's SpecificParam
/// would turn some bad values into silent ones).
class CheckedParam final : public ob::GenericParam {
 public:
  CheckedParam(const std::string& name, std::function<void(const std::string&)> set,
               std::function<std::string()> get, const std::string& range)
      : ob::GenericParam(name), set_(std::move(set)), get_(std::move(get)) {
    setRangeSuggestion(range);
  }
  bool setValue(const std::string& value) override {
    set_(value);
    return true;
  }
  std::string getValue() const override { return get_(); }

 private:
  std::function<void(const std::string&)> set_;
  std::function<std::string()> get_;
};

template <typename E>
void declareChoice(ob::ParamSet& set, const std::string& name, E& field,
                   const std::vector<std::pair<std::string, E>>& choices) {
  std::string known;
  for (const auto& c : choices) known += (known.empty() ? "" : ",") + c.first;
  set.add(std::make_shared<CheckedParam>(
      name,
      [name, &field, choices, known](const std::string& v) {
        for (const auto& c : choices) {
          if (c.first == v) {
            field = c.second;
            return;
          }
        }
        fail(name, v, "is not one of " + known);
      },
      [&field, choices] {
        for (const auto& c : choices)
          if (c.second == field) return c.first;
        return std::string();
      },
      known));
}

void declareBool(ob::ParamSet& set, const std::string& name, bool& field) {
  set.add(std::make_shared<CheckedParam>(
      name, [name, &field](const std::string& v) { field = parseBool(name, v); },
      [&field] { return std::string(field ? "1" : "0"); }, "0,1"));
}

/// The fields that mode=paper and mode=default set.
void copyModeFields(const QMPSettings& from, QMPSettings& to) {
  to.restriction.share = from.restriction.share;
  to.liftPath = from.liftPath;
  to.connect = from.connect;
  to.solvedLevelWeight = from.solvedLevelWeight;
}

}  // namespace

double RestrictionSchedule::shareAt(std::size_t n) const {
  return share / (1.0 + static_cast<double>(n) / decay);
}

double RestrictionSchedule::tubeAt(std::size_t n, double epsilon, double extent) const {
  const double first = tube * epsilon;
  if (widen == 0) return first;
  const auto doublings = std::min<std::size_t>(maxDoublings, n / widen);
  return std::min(std::ldexp(first, static_cast<int>(doublings)), extent);
}

bool RestrictionSchedule::fullAt(std::size_t n, double epsilon, double extent) const {
  if (widen == 0) return false;
  std::size_t d = 0;
  for (double t = tube * epsilon; t < extent && d < maxDoublings; t *= 2.0) ++d;
  return n >= static_cast<std::size_t>(widen) * d;
}

QMPSettings QMPSettings::paper() {
  QMPSettings s;
  s.restriction.share = 0.0;
  s.liftPath = false;
  s.connect = ConnectStrategy::Graph;
  s.solvedLevelWeight = 1.0;
  return s;
}

bool QMPSettings::isPaper() const {
  const QMPSettings p = paper();
  return restriction.share == p.restriction.share && liftPath == p.liftPath &&
         connect == p.connect && solvedLevelWeight == p.solvedLevelWeight;
}

void QMPSettings::validate() const {
  forEachNumber(*this, [](const char* name, const auto& field, auto lo, auto hi) {
    using T = std::decay_t<decltype(field)>;
    if (!(field >= static_cast<T>(lo) && field <= static_cast<T>(hi)))
      fail(name, format(field), "is outside its range " + rangeText<T>(lo, hi));
  });
}

void declareParams(ob::ParamSet& set, QMPSettings& settings) {
  forEachNumber(settings, [&set](const char* name, auto& field, auto lo, auto hi) {
    using T = std::decay_t<decltype(field)>;
    const std::string key = name;
    set.add(std::make_shared<CheckedParam>(
        key,
        [key, &field, lo, hi](const std::string& v) {
          field = parseNumber<T>(key, v, static_cast<T>(lo), static_cast<T>(hi));
        },
        [&field] { return format(field); },
        format(static_cast<T>(lo)) + ":" + format(static_cast<T>(hi))));
  });
  declareChoice<Metric>(set, "metric", settings.metric,
                        {{"graph", Metric::Graph}, {"plain", Metric::Plain}});
  declareChoice<ConnectStrategy>(
      set, "connect", settings.connect,
      {{"straight", ConnectStrategy::Straight}, {"graph", ConnectStrategy::Graph}});
  declareBool(set, "lift_path", settings.liftPath);
  declareBool(set, "lift_order_from_below", settings.liftOrderFromBelow);
  declareBool(set, "lift_fibre_axes", settings.liftFibreAxes);
  declareBool(set, "connect_within_component", settings.connectWithinComponent);
  set.add(std::make_shared<CheckedParam>(
      "mode",
      [&settings](const std::string& v) {
        if (v == "paper") {
          copyModeFields(QMPSettings::paper(), settings);
        } else if (v == "default") {
          copyModeFields(QMPSettings{}, settings);
        } else {
          fail("mode", v, "is not one of paper,default");
        }
      },
      [&settings] { return std::string(settings.isPaper() ? "paper" : "default"); },
      "paper,default"));
}

}  // namespace qmp::planners
