// `qmp check PROBLEM PATH.json`: re-checks a saved path against its problem.
#include <iostream>
#include <sstream>

#include "commands.h"
#include "load_problem.h"
#include "qmp/problem/check_path.h"

namespace qmp::cli {

int runCheck(const CheckArgs& args) {
  LoadOptions options;
  options.packagePath = args.packagePath;
  const problem::Problem problem = loadProblem(args.problem, options);
  const std::vector<std::vector<double>> waypoints =
      problem::readSavedPath(args.path, problem.start.size());
  const problem::PathCheck check = problem::checkPath(problem, waypoints, args.step);
  if (!check.valid) {
    std::cerr << "qmp check: " << args.path << ": invalid: " << check.reason << std::endl;
    return 1;
  }
  std::ostringstream line;
  line << "qmp check: " << args.path << ": valid: " << waypoints.size() << " states, "
       << waypoints.size() - 1 << " segments, " << check.checks << " states checked at a step of "
       << check.step << (check.metric ? " m" : " (space distance)");
  std::cout << line.str() << std::endl;
  return 0;
}

}  // namespace qmp::cli
