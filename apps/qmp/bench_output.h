/// @file
/// @brief What `qmp bench`, `qmp merge` and `qmp campaign` write from
/// finished experiments: OMPL logs, a JSON summary, a box plot and a
/// Planner Arena database.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "qmp/bench/ompl_log.h"

namespace qmp::cli {

struct BenchOutputs {
  std::string command;  ///< "bench", "merge", ...: the messages' prefix
  std::string log;      ///< one per experiment (bench::numberedPath); empty: none
  std::string json;
  std::string db;  ///< from the logs; needs `log`
  std::string plot;
  bool quiet{false};
  std::optional<std::pair<unsigned, unsigned>> shard;  ///< recorded in the JSON
};

/// The explicit path, else the log's path with `extension`, else none.
std::string besideLog(const std::optional<std::string>& given, const std::string& log,
                      const char* extension);

/// The outputs that `args` (BenchArgs or MergeArgs) asks for: its log and
/// JSON, and the database and plot beside the log unless given.
template <class Args>
BenchOutputs outputsOf(const char* command, const Args& args) {
  BenchOutputs outputs;
  outputs.command = command;
  outputs.log = args.log;
  outputs.json = args.json;
  outputs.db = besideLog(args.db, args.log, ".db");
  outputs.plot = besideLog(args.plot, args.log, ".svg");
  outputs.quiet = args.quiet;
  return outputs;
}

/// Checks the paths before any run: distinct, a database only from a log,
/// and ompl_benchmark_statistics installed when a database is asked for.
/// @throws InputError naming the option.
void checkOutputs(const BenchOutputs& outputs, std::size_t experiments);

/// Writes the outputs and prints each experiment's table on stdout; the
/// database last, as the one step that runs another program.
/// @throws InputError for a file that cannot be written.
void writeOutputs(const std::vector<bench::LogExperiment>& experiments,
                  const BenchOutputs& outputs);

}  // namespace qmp::cli
