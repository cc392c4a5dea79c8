#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_output.h"
#include "commands.h"
#include "load_problem.h"
#include "qmp/bench/benchmark.h"
#include "qmp/bench/campaign.h"
#include "qmp/bench/merge.h"
#include "qmp/bench/ompl_log.h"
#include "qmp/bench/process.h"
#include "qmp/error.h"

namespace qmp::cli {

namespace {

namespace fs = std::filesystem;

std::string lastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

void makeFolders(const std::string& out) {
  std::error_code ec;
  for (const char* sub : {"shards", "logs"}) {
    fs::create_directories(fs::path(out) / sub, ec);
    if (ec)
      throw InputError("campaign: cannot make the folder '" + (fs::path(out) / sub).string() +
                       "': " + ec.message());
  }
}

/// Builds every problem and planner once, so that a bad one fails here and
/// not in every shard.
void check(const bench::Campaign& c) {
  bench::BenchOptions options;
  options.planners = c.planners;
  options.runs = c.runs;
  options.timeLimit = c.timeLimit;
  options.seed = c.seed;
  options.plannerParams = c.params;
  std::vector<bench::BenchProblem> problems;
  for (const std::string& spec : c.problems)
    problems.push_back({spec, [spec] { return loadProblem(spec); }});
  // A shard beyond the last triple runs nothing but builds everything.
  options.shardCount = static_cast<unsigned>(c.triples() + 1);
  options.shardIndex = static_cast<unsigned>(c.triples());
  options.quiet = true;
  bench::runCampaign(problems, options);
}

int runLocal(const bench::Campaign& c, const CampaignArgs& args,
             const bench::CampaignLayout& layout) {
  const std::string qmp = bench::ownExecutable();
  std::vector<bench::ChildProcess> workers;
  for (unsigned k = 0; k < args.jobs; ++k) {
    const std::string shard = std::to_string(k);
    std::vector<std::string> argv{qmp};
    for (std::string& a : bench::shardArguments(c, shard, args.jobs, layout)) argv.push_back(a);
    workers.emplace_back(qmp, argv, layout.shardOutput(shard));
  }
  if (!args.quiet)
    std::cerr << "qmp campaign: " << c.triples() << " runs in " << args.jobs
              << " worker processes; their output is in " << layout.outDir << "/logs/" << std::endl;
  std::string failed;
  bool badInput = false;
  for (unsigned k = 0; k < workers.size(); ++k) {
    const int status = workers[k].wait();
    if (status == 0) continue;
    badInput = badInput || status == 2;
    const std::string out = layout.shardOutput(std::to_string(k));
    if (failed.empty())
      failed = "shard " + std::to_string(k) + " exited with status " + std::to_string(status) +
               " (" + lastLine(out) + "; see " + out + ")";
  }
  if (!failed.empty()) {
    if (badInput) throw InputError("campaign: " + failed);
    throw std::runtime_error("campaign: " + failed);
  }

  std::vector<bench::SourcedLog> logs;
  const std::size_t problems = c.problems.size();
  for (unsigned k = 0; k < args.jobs; ++k)
    for (std::size_t p = 0; p < problems; ++p) {
      const std::string path = bench::numberedPath(layout.shardLog(std::to_string(k)), p, problems);
      logs.push_back({path, bench::readLogFile(path)});
    }
  BenchOutputs outputs;
  outputs.command = "campaign";
  outputs.log = layout.mergedLog();
  outputs.json = layout.mergedJson();
  outputs.db = layout.mergedDb();
  outputs.plot = layout.mergedPlot();
  outputs.quiet = args.quiet;
  const std::vector<bench::LogExperiment> merged = bench::mergeLogs(logs);
  checkOutputs(outputs, merged.size());
  writeOutputs(merged, outputs);
  return 0;
}

void writeScript(const std::string& path, const std::string& text) {
  {
    std::ofstream out(path);
    if (!out || !(out << text) || !out.flush())
      throw InputError("campaign: cannot write '" + path + "'");
  }
  std::error_code ec;
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
}

int writeSlurm(const bench::Campaign& c, const CampaignArgs& args,
               const bench::CampaignLayout& layout) {
  const bench::SlurmScripts scripts =
      bench::slurmScripts(c, args.jobs, bench::ownExecutable(), layout);
  writeScript(layout.outDir + "/campaign.sbatch", scripts.array);
  writeScript(layout.outDir + "/merge.sbatch", scripts.merge);
  writeScript(layout.outDir + "/submit.sh", scripts.submit);
  if (!args.quiet)
    std::cerr << "qmp campaign: wrote " << layout.outDir << "/campaign.sbatch (" << args.jobs
              << " array tasks), merge.sbatch and submit.sh; run " << layout.outDir
              << "/submit.sh to submit both" << std::endl;
  return 0;
}

}  // namespace

int runCampaign(const CampaignArgs& args) {
  if (args.local == args.slurm)
    throw InputError("campaign: give one of --local (run here) and --slurm (write job scripts)");
  const bench::Campaign c = bench::loadCampaign(args.file);
  if (args.jobs > c.triples())
    throw InputError("campaign: --jobs " + std::to_string(args.jobs) + " is more than the " +
                     std::to_string(c.triples()) + " runs of " + args.file);
  check(c);
  bench::CampaignLayout layout;
  layout.outDir =
      fs::absolute(args.out.empty() ? c.name + "-results" : args.out).lexically_normal().string();
  if (!layout.outDir.empty() && layout.outDir.size() > 1 && layout.outDir.back() == '/')
    layout.outDir.pop_back();
  makeFolders(layout.outDir);
  return args.local ? runLocal(c, args, layout) : writeSlurm(c, args, layout);
}

}  // namespace qmp::cli
