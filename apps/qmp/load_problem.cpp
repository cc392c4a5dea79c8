#include "load_problem.h"

#include "qmp/problem/build.h"
#include "qmp/problem/builtin.h"

namespace qmp::cli {

problem::Problem loadProblem(const std::string& nameOrPath, const LoadOptions& options) {
  if (problem::isBuiltinName(nameOrPath)) {
    problem::BuiltinOptions builtin;
    if (options.delta) builtin.delta = *options.delta;
    return problem::makeBuiltin(nameOrPath, builtin);
  }
  problem::BuildOptions build;
  build.delta = options.delta;
  build.packagePath = options.packagePath;
  return problem::loadProblemFile(nameOrPath, build);
}

}  // namespace qmp::cli
