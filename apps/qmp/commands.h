/// @file
/// @brief The `qmp plan`, `qmp levels` and `qmp bench` subcommands, after
/// argument parsing.
///
/// Each returns the process exit code: 0 solved (plan: and certified),
/// 1 not solved, and throws InputError for bad input (main makes it 2).
#pragma once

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
  std::string problem;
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
  std::vector<std::string> params;  ///< "KEY=VALUE", for qmp
};

/// @throws InputError for a malformed "KEY=VALUE" or a key given twice.
std::map<std::string, std::string> parseParams(const std::vector<std::string>& params);

int runPlan(const PlanArgs& args);
/// Returns 0 once the levels are printed.
int runLevels(const LevelsArgs& args);
int runBench(const BenchArgs& args);

}  // namespace qmp::cli
