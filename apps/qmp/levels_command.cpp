// `qmp levels PROBLEM`: the levels a problem plans on, coarse to fine, with
// their spaces and the builder's nesting check. Nothing is planned; the
// problem is built exactly as `qmp plan` builds it, so what is printed is
// what the planner gets.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include <ompl/base/StateSpace.h>

#include "commands.h"
#include "load_problem.h"
#include "qmp/spaces/quotient_space.h"

namespace qmp::cli {

namespace ob = ompl::base;

int runLevels(const LevelsArgs& args) {
  LoadOptions options;
  options.packagePath = args.packagePath;
  const problem::Problem problem = loadProblem(args.problem, options);

  std::ostringstream out;
  out << problem.name << ": " << problem.levels.size()
      << (problem.levels.size() == 1 ? " level" : " levels") << ", coarse to fine\n";
  std::size_t width = 0;
  for (const problem::Level& level : problem.levels) width = std::max(width, level.name.size());
  for (std::size_t k = 0; k < problem.levels.size(); ++k) {
    const problem::Level& level = problem.levels[k];
    const ob::StateSpace& space = *level.si->getStateSpace();
    out << "  " << k + 1 << ". " << level.name << std::string(width - level.name.size(), ' ')
        << "  " << std::left << std::setw(7) << problem::kindName(level.kind) << "  "
        << spaces::describeSpace(space) << "  dimension " << space.getDimension()
        << "  motion resolution " << level.resolution << "\n     " << level.description << '\n';
    if (k + 1 < problem.levels.size() && !level.nesting.empty())
      out << "     " << level.nesting << '\n';
    else if (k + 1 < problem.levels.size())
      out << "     nesting: not checked"
          << (level.kind == problem::Level::Kind::Builtin ? " (a built-in problem)" : "") << '\n';
  }
  bool heading = false;
  for (const std::string& notice : problem.notices) {
    const bool nestingLine =
        std::any_of(problem.levels.begin(), problem.levels.end(),
                    [&](const problem::Level& level) { return level.nesting == notice; });
    if (nestingLine) continue;  // printed with its level
    if (!heading) out << "notes:\n";
    heading = true;
    out << "  " << notice << '\n';
  }
  std::cout << out.str() << std::flush;
  return 0;
}

}  // namespace qmp::cli
