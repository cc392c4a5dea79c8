/// @file
/// @brief Runs planners repeatedly on problems, one seeded run at a time.
///
/// The runs are the triples (problem, planner, run index), in the canonical
/// order: problems as given, then planners as given, then run indices
/// 0 ... runs-1; triple i (0-based) of P problems x L planners x R runs is
/// i = (p L + l) R + r. Shard K of N (0 <= K < N) runs the triples with
/// i % N == K, so N shards together run every triple exactly once.
///
/// Each run has its own seed, runSeed(base seed, problem name, planner name,
/// run index), which does not depend on the shard: before the run,
/// ompl::RNG is reseeded with it, the problem is built again and the planner
/// is made afresh, so that the run draws the same random numbers in any
/// process and after any other runs. It is planned through an
/// ompl::tools::Benchmark of one run, on the problem's full
/// SpaceInformation (problem.full(), QMP's last level). Every planner, QMP
/// included, certifies and retries (problem/certifying_planner.h): a path
/// that fails problem.certify is dropped, the failing motion leaves the
/// planner's roadmap where it can, and the planner plans on with the rest of
/// the run's time; only a certified path counts as solved, and the run's
/// time includes every retry and certification. The log's runs carry
/// "certify retries INTEGER", "certify restarts INTEGER" and
/// "certification time REAL".
///
/// The results are one OMPL log experiment per problem (ompl_log.h), with
/// the run properties "seed INTEGER" and "run index INTEGER" added, and
/// experiment properties naming the campaign's problems and planners, so
/// that logs of shards can be merged (merge.h) into the logs an unsharded
/// run writes.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "qmp/bench/ompl_log.h"
#include "qmp/problem/problem.h"

namespace qmp::bench {

/// Where a benchmark stands, after each finished run.
struct BenchProgress {
  std::string problem;
  std::string planner;
  unsigned run{0};   ///< the run index of the run just finished
  unsigned runs{0};  ///< runs per planner
  unsigned plannerIndex{0};
  unsigned planners{0};
  unsigned done{0};    ///< runs of this process finished so far
  unsigned total{0};   ///< runs this process makes (its shard's share)
  bool solved{false};  ///< of the run just finished (certified)
};

/// A problem to benchmark: `load` builds it (again before every run).
struct BenchProblem {
  std::string spec;  ///< what the user named it by, for messages
  std::function<problem::Problem()> load;
};

struct BenchOptions {
  std::vector<std::string> planners;  ///< names of problem::plannerNames()
  unsigned runs{10};
  /// Seconds per run. A run's limit covers building its copy of the
  /// problem, the planner, the path's properties and its certification;
  /// and run k (0-based, in this process's order) ends by startedAt +
  /// (k + 1) timeLimit, so the first run also pays for what came before it
  /// (process start, loading the problems once for their names), and the
  /// whole benchmark holds to runs x timeLimit.
  double timeLimit{10};
  /// Where the schedule of the runs starts; unset: when runCampaign is
  /// called. The CLI passes its process start.
  std::optional<std::chrono::steady_clock::time_point> startedAt;
  /// The base seed of the runs' seeds; unset: one drawn from ompl::RNG's
  /// seed (then the runs differ from process to process).
  std::optional<unsigned> seed;
  unsigned shardIndex{0};  ///< 0-based
  unsigned shardCount{1};
  std::string logPath;                           ///< OMPL's log (one problem); empty: not written
  std::string jsonPath;                          ///< JSON summary; empty: not written
  bool quiet{false};                             ///< true: `progress` is not called
  bool simplify{false};                          ///< simplify solved paths (OMPL's simplifier)
  std::map<std::string, std::string> qmpParams;  ///< ParamSet overrides for qmp and qmpstar
  /// ParamSet overrides per planner name (qmpParams adds to "qmp" and "qmpstar").
  std::map<std::string, std::map<std::string, std::string>> plannerParams;
  std::function<void(const BenchProgress&)> progress;
};

struct PlannerSummary {
  std::string name;
  unsigned runs{0};
  unsigned solved{0};         ///< solved and certified
  /// Runs in which the planner returned a path but none was certified by
  /// the time limit (each that failed was retried while time was left).
  unsigned uncertified{0};
  unsigned certifyRetries{0};   ///< over all runs: solve() calls after a path failed
  unsigned certifyRestarts{0};  ///< of which with the planner cleared first
  std::vector<unsigned> retries;  ///< per run, the retries
  std::vector<double> times;  ///< per run, seconds; unsolved counted as the time limit
  std::vector<std::optional<double>> lengths;  ///< per run, empty when unsolved
  std::vector<unsigned> runIndices;            ///< per run
  std::vector<std::uint64_t> seeds;            ///< per run
  std::vector<bool> solvedFlags;               ///< per run, certified
  double median_time{0.0};
  std::optional<double> median_path_length;  ///< over the solved runs
  std::vector<std::string> notes;            ///< e.g. why a path failed certification
};

struct BenchResult {
  std::string problem;
  double timeLimit{0.0};
  unsigned seed{0};  ///< the base seed
  std::vector<PlannerSummary> planners;
};

/// The seed of one run: a hash of its triple and the base seed, in
/// [1, 2^31 - 1]. Changing any of the four changes it.
std::uint32_t runSeed(unsigned baseSeed, const std::string& problem, const std::string& planner,
                      unsigned runIndex);

/// Runs this shard's share of the triples; returns one experiment per
/// problem, in order (one with no planners when the shard has no run of it).
/// Writes no files (options.logPath and jsonPath are not used).
/// @throws InputError for an unknown planner or parameter, no planners or
/// problems, zero runs, a non-positive time limit, a bad shard, two problems
/// with one name, or a problem that cannot be built.
std::vector<LogExperiment> runCampaign(const std::vector<BenchProblem>& problems,
                                       const BenchOptions& options);

/// One problem, all runs (the shard options are honoured too), reusing
/// `problem` for every run (its copies share its spaces); writes
/// options.logPath and options.jsonPath if set.
/// @throws InputError as runCampaign, or for a log/JSON file that cannot be written.
BenchResult runBenchmark(const problem::Problem& problem, const BenchOptions& options);

/// The summary of one experiment of runCampaign or of a log.
BenchResult summarize(const LogExperiment& exp);

/// {"problem", "time_limit", "seed", "planners": [{"name", "runs", "solved",
/// "uncertified", "certify_retries", "certify_restarts", "retries", "times",
/// "lengths", "run_indices", "seeds", "solved_flags", "median_time",
/// "median_path_length", "notes"}]}
std::string toJson(const BenchResult& result);

/// One result: toJson(result); several: {"problems": [toJson(each), ...]}.
/// A shard adds "shard": {"index", "count"}.
std::string toJson(const std::vector<BenchResult>& results,
                   std::optional<std::pair<unsigned, unsigned>> shard = std::nullopt);

/// A fixed-width table, one row per planner, for a terminal.
std::string formatTable(const BenchResult& result);

}  // namespace qmp::bench
