/// @file
/// @brief From a problem name to a wired Problem: a built-in problem
/// ("builtin:hypercube-6"), a qmp YAML file or an OMPL.app `.cfg` file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "qmp/problem/problem.h"

namespace qmp::problem {

struct LoadOptions {
  /// Clearance inflation of disk/sphere levels; unset: the problem's default.
  std::optional<double> delta;
  /// Folders searched for package:// URIs, after the problem file's own
  /// package_path and before ROS_PACKAGE_PATH.
  std::vector<std::string> packagePath;
};

/// `pathOrBuiltin` is a built-in name ("builtin:hypercube-10", see
/// builtin.h) or the path of a `.yaml`/`.yml` or `.cfg` problem file.
/// @throws InputError for an unknown built-in, a file that cannot be read,
/// or a problem that cannot be built, with one line naming the file and field.
Problem load(const std::string& pathOrBuiltin, const LoadOptions& options = {});

}  // namespace qmp::problem
