/// @file
/// @brief The CLI's one entry point from a PROBLEM argument to a wired
/// Problem: problem::load (load.h).
#pragma once

#include <string>

#include "qmp/problem/load.h"

namespace qmp::cli {

using LoadOptions = problem::LoadOptions;

/// `nameOrPath` is a builtin name ("builtin:hypercube-10") or a problem file.
/// @throws InputError for an unknown builtin or a file that cannot be read.
inline problem::Problem loadProblem(const std::string& nameOrPath,
                                    const LoadOptions& options = {}) {
  return problem::load(nameOrPath, options);
}

}  // namespace qmp::cli
