/// @file
/// @brief The CLI's one entry point from a PROBLEM argument to a wired Problem.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "qmp/problem/problem.h"

namespace qmp::cli {

struct LoadOptions {
  /// Clearance inflation of disk/sphere levels; unset: the problem's default.
  std::optional<double> delta;
  /// --package-path folders for package:// URIs.
  std::vector<std::string> packagePath;
};

/// `nameOrPath` is a builtin name ("builtin:hypercube-10") or a problem file.
/// @throws InputError for an unknown builtin or a file that cannot be read.
problem::Problem loadProblem(const std::string& nameOrPath, const LoadOptions& options = {});

}  // namespace qmp::cli
