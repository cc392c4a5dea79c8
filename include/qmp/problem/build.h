/// @file
/// @brief From a problem file to a wired Problem: the robot, its nested
/// robots (the levels), the world, the validity checkers and the certifier.
///
/// The coordinates of the full robot are ordered level by level: the base,
/// then the joints of level 1, then the joints that level 2 adds, and so
/// on. So every level's space is the first coordinates of the next one's,
/// which is what the quotient maps of spaces/ require (for example Baxter's
/// R^5 < R^7 < R^12 < R^14 with the second arm after the first).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "qmp/problem/problem.h"
#include "qmp/problem/spec.h"

namespace qmp::problem {

struct BuildOptions {
  /// Extra package folders for package:// URIs (--package-path), searched
  /// after the problem file's package_path and before ROS_PACKAGE_PATH.
  std::vector<std::string> packagePath;
  /// Clearance inflation of sphere/disk levels (paper: 1.2); overrides the
  /// default, not a level's own `delta`.
  std::optional<double> delta;
  /// Random configurations for the nesting check (0 turns it off).
  unsigned nestingSamples{200};
};

/// Reads a `.yaml`/`.yml` or OMPL.app `.cfg` file and builds it.
/// @throws InputError with one line naming the file and the field.
Problem loadProblemFile(const std::string& path, const BuildOptions& options = {});

/// Builds a parsed specification.
Problem buildProblem(const ProblemSpec& spec, const BuildOptions& options = {});

}  // namespace qmp::problem
