#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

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

/// The explicit path, else the log's path with `extension`, else none.
std::string besideLog(const std::optional<std::string>& given, const std::string& log,
                      const char* extension) {
  if (given) return *given;
  if (log.empty()) return {};
  return fs::path(log).replace_extension(extension).string();
}

/// Two outputs at one path would overwrite each other (the database is
/// removed before it is written, which would delete a log of that name).
void requireDistinct(const std::vector<std::pair<const char*, std::string>>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      const auto& [a, pa] = outputs[i];
      const auto& [b, pb] = outputs[j];
      if (pa.empty() || pb.empty()) continue;
      if (fs::path(pa).lexically_normal() == fs::path(pb).lexically_normal())
        throw InputError("bench: " + std::string(a) + " and " + b + " are the same file '" + pa +
                         "'");
    }
}

void writeText(const std::string& path, const std::string& what, const std::string& text) {
  std::ofstream out(path);
  if (!out || !(out << text << '\n') || !out.flush())
    throw InputError("bench: cannot write the " + what + " '" + path + "'");
}

}  // namespace

int runBench(const BenchArgs& args) {
  const std::string db = besideLog(args.db, args.log, ".db");
  const std::string plot = besideLog(args.plot, args.log, ".svg");
  if (!db.empty() && args.log.empty())
    throw InputError("bench: --db '" + db +
                     "' is converted from the OMPL log, but --log is ''; give --log a file");
  requireDistinct({{"--log", args.log}, {"--json", args.json}, {"--db", db}, {"--plot", plot}});
  // Before the runs, which may take hours, rather than after them.
  if (!db.empty()) bench::requireStatisticsTool(db);

  const problem::Problem problem = loadProblem(args.problem);
  bench::BenchOptions options;
  options.planners = args.planners;
  options.runs = args.runs;
  options.timeLimit = args.timeLimit;
  options.seed = args.seed;
  options.logPath = args.log;
  options.jsonPath = args.json;
  options.quiet = args.quiet;
  options.simplify = args.simplify;
  options.qmpParams = parseParams(args.params);
  Throttle throttle;
  options.progress = [&throttle](const bench::BenchProgress& p) {
    if (!throttle.ready()) return;
    std::cerr << "qmp bench: " << p.planner << " (" << p.plannerIndex + 1 << '/' << p.planners
              << "), run " << p.run << '/' << p.runs << std::endl;
  };

  const bench::BenchResult result = bench::runBenchmark(problem, options);
  std::cout << bench::formatTable(result) << std::flush;
  const auto wrote = [&args](const std::string& path) {
    if (!args.quiet && !path.empty()) std::cerr << "qmp bench: wrote " << path << std::endl;
  };
  wrote(args.log);
  wrote(args.json);
  if (!plot.empty()) {
    writeText(plot, "box plot", bench::boxPlotSvg(result));
    wrote(plot);
  }
  // Last, as the one step that depends on another program: when it fails
  // (an InputError, exit code 2), every other output is already written.
  if (!db.empty()) {
    bench::writePlannerArenaDb(args.log, db);
    wrote(db);
  }
  return 0;
}

}  // namespace qmp::cli
