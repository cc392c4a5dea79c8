/// @file
/// @brief Campaign files: the problems x planners x runs of a benchmark, for
/// `qmp campaign`, which runs them as shards of `qmp bench` on one machine
/// or writes Slurm job scripts for them. docs/campaigns.md has the format.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace qmp::bench {

/// Settings of the Slurm job scripts (the campaign file's "slurm" section).
struct SlurmSettings {
  std::string partition;           ///< empty: the cluster's default
  std::string account;             ///< empty: none
  std::string mem;                 ///< e.g. "4G"; empty: the cluster's default
  std::string time;                ///< per array task, e.g. "02:00:00"; empty: estimated
  std::vector<std::string> extra;  ///< more "#SBATCH" options, e.g. "--qos=long"
};

struct Campaign {
  std::string path;  ///< the campaign file
  std::string name;  ///< "name", else the file's stem
  /// Builtin names as given; problem files as absolute paths (a relative
  /// path is relative to the campaign file's folder).
  std::vector<std::string> problems;
  std::vector<std::string> planners;
  unsigned runs{0};
  double timeLimit{0.0};
  unsigned seed{0};
  bool simplify{false};
  std::map<std::string, std::map<std::string, std::string>> params;  ///< per planner
  SlurmSettings slurm;

  std::size_t triples() const { return problems.size() * planners.size() * runs; }
};

/// @throws InputError naming the file and the field for a file that cannot
/// be read, an unknown or missing key, or a value of the wrong kind.
Campaign loadCampaign(const std::string& path);

/// Where the shards and the merge write, under `outDir`.
struct CampaignLayout {
  std::string outDir;
  std::string shardLog(const std::string& shard) const;     ///< shards/shard-<K>.log
  std::string shardJson(const std::string& shard) const;    ///< shards/shard-<K>.json
  std::string shardOutput(const std::string& shard) const;  ///< logs/shard-<K>.out
  std::string mergedLog() const;   ///< campaign.log (campaign.<i>.log for several problems)
  std::string mergedDb() const;    ///< campaign.db
  std::string mergedJson() const;  ///< campaign.json
  std::string mergedPlot() const;  ///< campaign.svg
};

/// The arguments after the program's name of `qmp bench` for shard `shard`
/// (a number, or a shell variable such as "$SLURM_ARRAY_TASK_ID") of `shards`.
std::vector<std::string> shardArguments(const Campaign& campaign, const std::string& shard,
                                        unsigned shards, const CampaignLayout& layout);

/// The arguments after the program's name of `qmp merge` of every shard's logs.
std::vector<std::string> mergeArguments(const Campaign& campaign, unsigned shards,
                                        const CampaignLayout& layout);

/// Slurm's --time for one array task: the task's runs (ceil(triples /
/// shards)) x the time limit x 1.25, plus 5 s a run (building the problem,
/// certifying), plus 5 minutes, in whole minutes ("D-HH:MM:SS").
std::string shardTime(const Campaign& campaign, unsigned shards);

/// A job-array script (one shard per task), the merge job's script and a
/// submit script that submits both, the merge with --dependency=afterok.
struct SlurmScripts {
  std::string array;
  std::string merge;
  std::string submit;
};

/// `qmp` is the executable the jobs run (on a file system the nodes share).
SlurmScripts slurmScripts(const Campaign& campaign, unsigned shards, const std::string& qmp,
                          const CampaignLayout& layout);

/// Quotes `word` for a POSIX shell, unless it is a "$VARIABLE" or needs none.
std::string shellQuote(const std::string& word);

}  // namespace qmp::bench
