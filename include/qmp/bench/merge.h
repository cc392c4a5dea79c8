/// @file
/// @brief Merges the logs of a campaign's shards into the logs of one run.
///
/// Each shard of `qmp bench --shard K/N` writes, per problem, an OMPL log of
/// its share of the runs (benchmark.h), with the experiment properties
/// "problem index", "problems", "planners" and "planner ids" and the run
/// properties "run index" and "seed". mergeLogs checks that the logs are of
/// one campaign (same problems, planners, runs, time limit and base seed)
/// and together hold every run exactly once, then orders them as an
/// unsharded run does: problems, planners and runs in the campaign's order.
/// Only what describes the process differs from an unsharded run's logs:
/// host (the hosts, comma-separated), start (the earliest), total duration
/// (the sum), the setup text (the shard's that ran the first run).
#pragma once

#include <string>
#include <vector>

#include "qmp/bench/ompl_log.h"

namespace qmp::bench {

struct SourcedLog {
  std::string source;  ///< the file it was read from, for messages
  LogExperiment exp;
};

/// One experiment per problem of the campaign, in its order.
/// @throws InputError naming the file(s) and the field: a log that `qmp
/// bench` did not write, logs of different campaigns, a run that is in two
/// logs, or a problem, planner or run that is in none.
std::vector<LogExperiment> mergeLogs(const std::vector<SourcedLog>& logs);

}  // namespace qmp::bench
