#include <string>
#include <vector>

#include "bench_output.h"
#include "commands.h"
#include "qmp/bench/merge.h"
#include "qmp/bench/ompl_log.h"
#include "qmp/error.h"

namespace qmp::cli {

int runMerge(const MergeArgs& args) {
  const BenchOutputs outputs = outputsOf("merge", args);

  std::vector<bench::SourcedLog> logs;
  for (const std::string& path : args.logs) logs.push_back({path, bench::readLogFile(path)});
  const std::vector<bench::LogExperiment> merged = bench::mergeLogs(logs);
  checkOutputs(outputs, merged.size());
  // A merged log must not overwrite a log still to be read (they are all read by now,
  // but the next merge of the same shards would read a merged one).
  for (std::size_t i = 0; i < merged.size(); ++i)
    for (const std::string& in : args.logs)
      if (!outputs.log.empty() && bench::numberedPath(outputs.log, i, merged.size()) == in)
        throw InputError("merge: --log would overwrite the shard log '" + in + "'");
  writeOutputs(merged, outputs);
  return 0;
}

}  // namespace qmp::cli
