#include "qmp/problem/load.h"

#include "qmp/problem/build.h"
#include "qmp/problem/builtin.h"

namespace qmp::problem {

Problem load(const std::string& pathOrBuiltin, const LoadOptions& options) {
  if (isBuiltinName(pathOrBuiltin)) {
    BuiltinOptions builtin;
    if (options.delta) builtin.delta = *options.delta;
    return makeBuiltin(pathOrBuiltin, builtin);
  }
  BuildOptions build;
  build.delta = options.delta;
  build.packagePath = options.packagePath;
  return loadProblemFile(pathOrBuiltin, build);
}

}  // namespace qmp::problem
