/// @file
/// @brief Runs planners repeatedly on one problem through ompl::tools::Benchmark.
///
/// Every planner plans on the same SpaceInformation (problem.full(), QMP's
/// last level), so all share one validity checker and one motion validator.
/// Each solved path is re-checked with problem.certify; a path that fails is
/// counted as unsolved. The results go to OMPL's standard log (readable by
/// ompl_benchmark_statistics.py / Planner Arena) and to a JSON summary.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "qmp/problem/problem.h"

namespace qmp::bench {

/// Where a benchmark stands, after each finished run.
struct BenchProgress {
  std::string planner;
  unsigned run{0};  ///< runs of `planner` finished so far
  unsigned runs{0};
  unsigned plannerIndex{0};
  unsigned planners{0};
  bool solved{false};  ///< of the run just finished (certified)
};

struct BenchOptions {
  std::vector<std::string> planners;  ///< names of problem::plannerNames()
  unsigned runs{10};
  double timeLimit{10};  ///< seconds per run
  /// The seed of ompl::RNG. Seed it before building the problem (the CLI
  /// does); if it differs from ompl::RNG::getSeed(), runBenchmark reseeds,
  /// which makes only the RNGs created afterwards (the planners') follow it.
  std::optional<unsigned> seed;
  std::string logPath;                           ///< OMPL's log; empty: not written
  std::string jsonPath;                          ///< JSON summary; empty: not written
  bool quiet{false};                             ///< true: `progress` is not called
  bool simplify{false};                          ///< simplify solved paths (OMPL's simplifier)
  std::map<std::string, std::string> qmpParams;  ///< ParamSet overrides for qmp
  std::function<void(const BenchProgress&)> progress;
};

struct PlannerSummary {
  std::string name;
  unsigned runs{0};
  unsigned solved{0};         ///< solved and certified
  unsigned uncertified{0};    ///< solved by the planner, rejected by certify
  std::vector<double> times;  ///< per run, seconds; unsolved counted as the time limit
  std::vector<std::optional<double>> lengths;  ///< per run, empty when unsolved
  double median_time{0.0};
  std::optional<double> median_path_length;  ///< over the solved runs
  std::vector<std::string> notes;            ///< e.g. why a path failed certification
};

struct BenchResult {
  std::string problem;
  double timeLimit{0.0};
  unsigned seed{0};  ///< ompl::RNG's seed during the benchmark
  std::vector<PlannerSummary> planners;
};

/// @throws InputError for an unknown planner or parameter, no planners,
/// zero runs, a non-positive time limit, or a log/JSON file that cannot be written.
BenchResult runBenchmark(const problem::Problem& problem, const BenchOptions& options);

/// {"problem", "time_limit", "seed", "planners": [{"name", "runs", "solved",
/// "uncertified", "times", "lengths", "median_time", "median_path_length", "notes"}]}
std::string toJson(const BenchResult& result);

/// A fixed-width table, one row per planner, for a terminal.
std::string formatTable(const BenchResult& result);

}  // namespace qmp::bench
