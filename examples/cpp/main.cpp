// Loads a problem (a problem file or a built-in name, default
// builtin:hypercube-6), plans it with QMP and prints the result.
// Exit code: 0 solved and certified, 1 not solved, 2 bad input.
#include <iostream>
#include <string>

#include <ompl/util/Console.h>

#include "qmp/error.h"
#include "qmp/problem/load.h"
#include "qmp/problem/plan.h"
#include "qmp/version.h"

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "builtin:hypercube-6";
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  try {
    const qmp::problem::Problem problem = qmp::problem::load(name);
    qmp::problem::PlanRequest request;
    request.planner = "qmp";
    request.timeLimit = 30.0;
    request.seed = 1;
    const qmp::problem::PlanResult result = qmp::problem::plan(problem, request);

    std::cout << "qmp " << qmp::kVersion << ", " << problem.name << ": " << result.status;
    if (result.length)
      std::cout << ", " << result.path.size() << " waypoints, length " << *result.length;
    if (result.certified) std::cout << ", certified at " << result.certificateResolution << " m";
    std::cout << '\n';
    for (const qmp::problem::LevelStatistics& level : result.levels)
      std::cout << "  " << level.name << ": " << level.vertices << " vertices\n";
    if (!result.solved()) std::cout << "not solved: " << result.reason << '\n';
    return result.solved() ? 0 : 1;
  } catch (const qmp::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
