#include <iostream>

#include "commands.h"
#include "load_problem.h"
#include "progress.h"
#include "qmp/bench/benchmark.h"

namespace qmp::cli {

int runBench(const BenchArgs& args) {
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
  std::cout << bench::formatTable(result);
  if (!args.quiet) {
    if (!args.log.empty()) std::cerr << "qmp bench: wrote " << args.log << std::endl;
    if (!args.json.empty()) std::cerr << "qmp bench: wrote " << args.json << std::endl;
  }
  return 0;
}

}  // namespace qmp::cli
