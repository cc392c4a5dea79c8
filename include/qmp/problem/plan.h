/// @file
/// @brief One planning query on a wired Problem, start to finish: the
/// start and goal checked, the planner run, its path certified, simplified
/// and certified again, all within one time limit.
///
/// This is the pipeline of `qmp plan`, for programs and the Python module.
/// The request and the result are plain data (waypoints are vectors of
/// reals in the order of Problem::start), so that callers need no OMPL.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "qmp/problem/problem.h"

namespace qmp::problem {

struct PlanRequest {
  /// A name of plannerNames(); unset: the problem file's, else "qmp".
  std::optional<std::string> planner;
  /// Seconds for the whole query: solving, certification and
  /// simplification share it. Unset: the problem file's, else 10 s.
  std::optional<double> timeLimit;
  /// Seeds QMP's own RNG and the path simplifier's; unset: the problem
  /// file's seed, if it has one. The other planners draw from ompl::RNG,
  /// whose seed (ompl::RNG::setSeed) must be set before the problem is
  /// built for their runs to repeat.
  std::optional<std::uint64_t> seed;
  /// Planner parameters (OMPL ParamSet names), over the problem file's
  /// (which apply only when the planner is the file's).
  std::map<std::string, std::string> params;
  /// Shorten a certified path with OMPL's PathSimplifier and certify it again.
  bool simplify{true};
  /// Called about once a second while the planner runs, from another
  /// thread, with one line of progress ("qmp, 3 s, level vertices 120 80");
  /// empty: no progress.
  std::function<void(const std::string&)> progress;
  /// Where the time limit starts; unset: when plan() is called. The CLI
  /// passes its own start, so that the limit holds for the whole command,
  /// loading the problem included.
  std::optional<std::chrono::steady_clock::time_point> startedAt;
  /// Planners raced on copies of the problem (planRace, race.h); plan()
  /// takes only 1.
  unsigned threads{1};
  /// Asked from the planner's threads (also during one long motion check):
  /// once it returns true, planning, certification and simplification stop
  /// as at the time limit. Must be thread-safe and cheap (an atomic load).
  /// The Python module's Ctrl-C sets it. Empty: none.
  std::function<bool()> cancel;
};

/// The size of one level's graph; edges unknown for QRRT's trees.
struct LevelStatistics {
  std::string name;
  std::size_t vertices{0};
  std::optional<std::size_t> edges;
};

struct PlanResult {
  std::string planner;    ///< the planner that ran
  double timeLimit{0.0};  ///< seconds, as resolved from the request and problem
  /// The request's or problem's seed, else ompl::RNG::getSeed().
  std::uint64_t seed{0};
  /// solved, timeout, invalid start, invalid goal, approximate,
  /// uncertified, error or failed.
  std::string status;
  std::string reason;  ///< empty when solved
  double time{0.0};    ///< seconds the planner ran
  /// The reported path (the simplified one if that certified) and the
  /// planner's own, as waypoints of the full robot; empty unless a path
  /// was found.
  std::vector<std::vector<double>> path, rawPath;
  std::optional<double> length, rawLength;
  bool simplified{false};    ///< `path` is the simplified one
  double simplifyTime{0.0};  ///< seconds, certification of the result included
  /// Why `path` is not (fully) simplified although simplification ran:
  /// rejected by the certificate, or stopped by the time limit.
  std::string simplifyNote;
  bool certified{false};              ///< `path` passed the problem's certificate
  double certificateResolution{0.0};  ///< metres
  std::vector<LevelStatistics> levels;
  /// Racers of planRace (1 for plan) and the index of the one reported,
  /// whose seed is `seed`.
  unsigned threads{1};
  unsigned winner{0};
  /// The planner after solving, for its roadmaps (ompl::base::PlannerData).
  ompl::base::PlannerPtr plannerObject;

  /// Solved and certified.
  bool solved() const { return status == "solved" && certified; }
};

/// Runs `request` on `problem`. A problem is not safe to plan on from two
/// threads at once (its checkers keep scratch space).
/// @throws InputError for an unknown planner, an unknown or rejected
/// parameter, or a time limit that is not a positive number.
PlanResult plan(const Problem& problem, const PlanRequest& request = {});

}  // namespace qmp::problem
