/// @file
/// @brief OMPL's benchmark log, read and written without ompl::tools::Benchmark.
///
/// The format is the one ompl::tools::Benchmark::saveResultsToStream writes
/// (OMPL 1.5) and ompl_benchmark_statistics reads: one experiment per file;
/// per planner its common properties ("key = value"), the names of its run
/// properties ("name TYPE"), one line per run ("v1; v2; ...; "), and, for
/// planners that report progress, one line of time points per run.
/// `qmp bench` writes its logs with writeLog so that logs of shards can be
/// read back, merged and written again in the same format.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace qmp::bench {

/// One planner's block of a log.
struct LogPlanner {
  std::string name;                                      ///< e.g. "geometric_QMP"
  std::map<std::string, std::string> common;             ///< key -> value
  std::vector<std::map<std::string, std::string>> runs;  ///< "name TYPE" -> value
  /// "name TYPE" of the progress properties; empty with hasProgress false.
  std::vector<std::string> progressNames;
  bool hasProgress{false};
  /// Per run, the time points as OMPL writes them ("v1,v2,...,;" each).
  std::vector<std::string> progress;
};

/// One experiment (one problem) of a log.
struct LogExperiment {
  std::string version;  ///< after "OMPL version " (empty for Debian's 1.5.2)
  std::string name;
  std::map<std::string, std::string> properties;  ///< "name TYPE" -> value
  std::string host;
  std::string startTime;  ///< as OMPL writes it: "YYYY-MM-DD HH:MM:SS"
  std::string setupInfo;  ///< without the <<<| |>>> lines; ends with a newline
  std::string cpuInfo;
  std::uint64_t seed{0};
  double timeLimit{0.0};
  double memoryLimit{0.0};
  unsigned runCount{0};  ///< "runs per planner"
  double totalDuration{0.0};
  std::vector<std::string> enums;  ///< "status|Unknown status|..."
  std::vector<LogPlanner> planners;
};

/// Writes `exp` in OMPL's format; run properties are the union over the
/// planner's runs, sorted, a missing one written empty (as OMPL does).
/// @returns whether the stream is still good.
bool writeLog(std::ostream& out, const LogExperiment& exp);

/// @throws InputError naming `source` (a file name, for messages), the line
/// and what was expected, for a log that is not in OMPL's format.
LogExperiment readLog(std::istream& in, const std::string& source);

/// readLog of a file. @throws InputError also when it cannot be opened.
LogExperiment readLogFile(const std::string& path);

}  // namespace qmp::bench

namespace qmp::bench {

/// Where experiment `index` of `count` goes when a command writes one log
/// per problem: `path` itself for a single one, else `path` with
/// ".<index>" before its extension ("bench.log" -> "bench.0.log").
std::string numberedPath(const std::string& path, std::size_t index, std::size_t count);

}  // namespace qmp::bench
