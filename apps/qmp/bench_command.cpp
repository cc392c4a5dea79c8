#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "bench_output.h"
#include "commands.h"
#include "load_problem.h"
#include "progress.h"
#include "qmp/bench/benchmark.h"
#include "qmp/bench/box_plot.h"
#include "qmp/bench/planner_arena.h"
#include "qmp/error.h"

namespace qmp::cli {

namespace {

namespace fs = std::filesystem;

void writeText(const std::string& command, const std::string& path, const std::string& what,
               const std::string& text) {
  std::ofstream out(path);
  if (!out || !(out << text << '\n') || !out.flush())
    throw InputError(command + ": cannot write the " + what + " '" + path + "'");
}

/// "K/N" with 0 <= K < N.
std::pair<unsigned, unsigned> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto number = [](const std::string& s) -> std::optional<unsigned> {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
      return std::nullopt;
    return static_cast<unsigned>(std::stoul(s));
  };
  const auto k = slash == std::string::npos ? std::nullopt : number(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : number(text.substr(slash + 1));
  if (!k || !n || *n == 0 || *k >= *n)
    throw InputError("bench: --shard '" + text +
                     "': expected K/N with 0 <= K < N (K counts from 0, as Slurm's "
                     "SLURM_ARRAY_TASK_ID of --array=0-(N-1))");
  return {*k, *n};
}

/// "PLANNER:KEY=VALUE" -> params[PLANNER][KEY] = VALUE.
std::map<std::string, std::map<std::string, std::string>> parsePlannerParams(
    const std::vector<std::string>& given) {
  std::map<std::string, std::map<std::string, std::string>> params;
  for (const std::string& p : given) {
    const auto colon = p.find(':');
    const auto eq = p.find('=');
    if (colon == std::string::npos || colon == 0 || eq == std::string::npos || eq < colon + 2)
      throw InputError("bench: --planner-param '" + p + "': expected PLANNER:KEY=VALUE");
    const std::string planner = p.substr(0, colon), key = p.substr(colon + 1, eq - colon - 1);
    if (!params[planner].emplace(key, p.substr(eq + 1)).second)
      throw InputError("bench: --planner-param '" + planner + ":" + key + "' is given twice");
  }
  return params;
}

}  // namespace

std::string besideLog(const std::optional<std::string>& given, const std::string& log,
                      const char* extension) {
  if (given) return *given;
  if (log.empty()) return {};
  return fs::path(log).replace_extension(extension).string();
}

void checkOutputs(const BenchOutputs& o, std::size_t experiments) {
  const std::string& c = o.command;
  if (!o.db.empty() && o.log.empty())
    throw InputError(c + ": --db '" + o.db +
                     "' is converted from the OMPL log, but --log is ''; give --log a file");
  // Two outputs at one path would overwrite each other (the database is
  // removed before it is written, which would delete a log of that name).
  std::vector<std::pair<std::string, std::string>> paths = {
      {"--json", o.json}, {"--db", o.db}, {"--plot", o.plot}};
  for (std::size_t i = 0; i < experiments; ++i)
    paths.emplace_back("--log", bench::numberedPath(o.log, i, experiments));
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      const auto& [a, pa] = paths[i];
      const auto& [b, pb] = paths[j];
      if (pa.empty() || pb.empty()) continue;
      if (fs::path(pa).lexically_normal() == fs::path(pb).lexically_normal())
        throw InputError(c + ": " + a + " and " + b + " are the same file '" + pa + "'");
    }
  // Before the runs, which may take hours, rather than after them.
  if (!o.db.empty()) bench::requireStatisticsTool(o.db);
}

void writeOutputs(const std::vector<bench::LogExperiment>& exps, const BenchOutputs& o) {
  const auto wrote = [&o](const std::string& path) {
    if (!o.quiet && !path.empty())
      std::cerr << "qmp " << o.command << ": wrote " << path << std::endl;
  };
  std::vector<bench::BenchResult> results;
  std::vector<std::string> logs;
  for (std::size_t i = 0; i < exps.size(); ++i) {
    results.push_back(bench::summarize(exps[i]));
    std::cout << bench::formatTable(results.back()) << std::flush;
    if (o.log.empty()) continue;
    logs.push_back(bench::numberedPath(o.log, i, exps.size()));
    std::ofstream out(logs.back());
    if (!out || !bench::writeLog(out, exps[i]) || !out.flush())
      throw InputError(o.command + ": cannot write the benchmark log '" + logs.back() + "'");
    wrote(logs.back());
  }
  if (!o.json.empty()) {
    writeText(o.command, o.json, "JSON summary", bench::toJson(results, o.shard));
    wrote(o.json);
  }
  if (!o.plot.empty()) {
    writeText(o.command, o.plot, "box plot", bench::boxPlotsSvg(results));
    wrote(o.plot);
  }
  // Last, as the one step that depends on another program: when it fails
  // (an InputError, exit code 2), every other output is already written.
  if (!o.db.empty()) {
    bench::writePlannerArenaDb(logs, o.db);
    wrote(o.db);
  }
}

int runBench(const BenchArgs& args) {
  BenchOutputs outputs = outputsOf("bench", args);

  bench::BenchOptions options;
  if (!args.shard.empty()) {
    std::tie(options.shardIndex, options.shardCount) = parseShard(args.shard);
    if (!args.seed)
      throw InputError("bench: --shard needs --seed: every shard must draw the same runs' seeds");
    outputs.shard = std::make_pair(options.shardIndex, options.shardCount);
  }
  checkOutputs(outputs, args.problems.size());
  options.planners = args.planners;
  options.runs = args.runs;
  options.timeLimit = args.timeLimit;
  options.startedAt = limitOrigin();
  options.seed = args.seed;
  options.quiet = args.quiet;
  options.simplify = args.simplify;
  options.qmpParams = parseParams(args.params);
  options.plannerParams = parsePlannerParams(args.plannerParams);
  Throttle throttle;
  options.progress = [&throttle](const bench::BenchProgress& p) {
    if (!throttle.ready()) return;
    std::cerr << "qmp bench: " << p.problem << ", " << p.planner << " (" << p.plannerIndex + 1
              << '/' << p.planners << "), run " << p.run << ": " << p.done << '/' << p.total
              << " runs done" << std::endl;
  };
  std::vector<bench::BenchProblem> problems;
  for (const std::string& spec : args.problems)
    problems.push_back({spec, [spec] { return loadProblem(spec); }});

  const std::vector<bench::LogExperiment> exps = bench::runCampaign(problems, options);
  writeOutputs(exps, outputs);
  return 0;
}

}  // namespace qmp::cli
