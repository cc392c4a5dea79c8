/// @file
/// @brief The `qmp plan`, `qmp levels` and `qmp bench` subcommands, after
/// argument parsing.
///
/// Each returns the process exit code: 0 solved (plan: and certified),
/// 1 not solved, and throws InputError for bad input (main makes it 2).
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace qmp::cli {

/// Planner, time limit, seed and parameters not given on the command line
/// come from the problem (a problem file's planner section), if it has them.
struct PlanArgs {
  std::string problem;
  std::optional<std::string> planner;  ///< default: the problem's, else qmp
  std::optional<double> timeLimit;     ///< default: the problem's, else 10 s
  std::optional<unsigned> seed;
  std::string output{"path.json"};
  bool quiet{false};
  std::vector<std::string> params;  ///< "KEY=VALUE"
  bool roadmap{false};              ///< add each level's roadmap to the JSON
  std::string view;                 ///< also write a viewer page here
  /// Shorten a certified path with OMPL's PathSimplifier, then certify it
  /// again (--no-simplify: false).
  bool simplify{true};
  std::vector<std::string> packagePath;  ///< --package-path folders
  /// A queries file (problem/queries.h); empty: the problem's start and goal.
  std::string queries;
  bool freshPlanner{false};  ///< with queries: a new planner per query
  unsigned threads{1};       ///< racers (problem/race.h)
};

/// `qmp levels PROBLEM`: print the levels without planning.
struct LevelsArgs {
  std::string problem;
  std::vector<std::string> packagePath;  ///< --package-path folders
};

struct BenchArgs {
  /// One or more; several make (problem, planner, run) triples in this order.
  std::vector<std::string> problems;
  std::vector<std::string> planners{"qmp", "prm", "rrtconnect"};
  unsigned runs{10};
  double timeLimit{10.0};
  std::optional<unsigned> seed;
  std::string log{"bench.log"};
  std::string json{"bench.json"};
  /// Planner Arena database and box plot; unset: the log path with
  /// extension .db / .svg (none when the log is not written); "": none.
  std::optional<std::string> db, plot;
  bool quiet{false};
  bool simplify{false};
  std::vector<std::string> params;         ///< "KEY=VALUE", for qmp
  std::vector<std::string> plannerParams;  ///< "PLANNER:KEY=VALUE"
  std::string shard;                       ///< "K/N", K 0-based; empty: all runs
};

/// `qmp merge LOG...`: the shards' logs into one set of outputs.
struct MergeArgs {
  std::vector<std::string> logs;
  std::string log{"merged.log"};  ///< the merged OMPL log(s), one per problem
  std::string json{"merged.json"};
  /// As in BenchArgs: unset, beside the merged log; "": none.
  std::optional<std::string> db, plot;
  bool quiet{false};
};

/// `qmp campaign FILE`: run a campaign file's shards here, or write Slurm scripts.
struct CampaignArgs {
  std::string file;
  bool local{false};
  bool slurm{false};
  unsigned jobs{1};  ///< shards: worker processes (--local), array tasks (--slurm)
  std::string out;   ///< empty: "<campaign name>-results"
  bool quiet{false};
};

/// `qmp check PROBLEM PATH.json`: re-check a saved path.
struct CheckArgs {
  std::string problem;
  std::string path;                      ///< the JSON written by `qmp plan`
  std::optional<double> step;            ///< metres; default: the certificate's
  std::vector<std::string> packagePath;  ///< --package-path folders
};

/// What `qmp plan` and `qmp bench` keep of their time limit for writing
/// their outputs and exiting (10 to 30 ms on the loaded 2-core machine).
constexpr std::chrono::milliseconds kExitReserve{20};

/// Where the time limits of `qmp plan` and `qmp bench` start: kExitReserve
/// before the process started (problem/process_start.h; static
/// initialisation if that is unknown), so that the whole command, its
/// outputs and exit included, ends by the limit.
std::chrono::steady_clock::time_point limitOrigin();

/// @throws InputError for a malformed "KEY=VALUE" or a key given twice.
std::map<std::string, std::string> parseParams(const std::vector<std::string>& params);

int runPlan(const PlanArgs& args);
/// Returns 0 once the levels are printed.
int runLevels(const LevelsArgs& args);
int runBench(const BenchArgs& args);
int runMerge(const MergeArgs& args);
int runCampaign(const CampaignArgs& args);
/// Returns 0 if the path is valid, 1 naming the first failing segment or state.
int runCheck(const CheckArgs& args);

}  // namespace qmp::cli
