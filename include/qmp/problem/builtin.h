/// @file
/// @brief Built-in problems with analytic geometry (no meshes):
///   builtin:hypercube-N (3 <= N <= 300), builtin:hypercube-N-step-S (its
///   levels R^2 < R^(2+S) < ... < R^N, 1 <= S <= N - 2), builtin:planar-arm,
///   builtin:nonsimple, builtin:spurious, builtin:double-l.
#pragma once

#include <string>
#include <vector>

#include "qmp/problem/problem.h"

namespace qmp::problem {

struct BuiltinOptions {
  double delta{1.2};  ///< clearance inflation of disk/sphere levels
};

/// True if `name` starts with "builtin:".
bool isBuiltinName(const std::string& name);
/// The names accepted by makeBuiltin (hypercube listed as "builtin:hypercube-N",
/// which also takes the form builtin:hypercube-N-step-S).
std::vector<std::string> builtinNames();
/// @throws InputError for an unknown name or an N or S out of range.
Problem makeBuiltin(const std::string& name, const BuiltinOptions& options = {});

}  // namespace qmp::problem
