/// @file
/// @brief Reads an OMPL.app problem file (.cfg, INI) into a ProblemSpec.
///
/// OMPL.app problems move one rigid mesh (SE(3), or SE(2) when the file
/// gives only x, y and theta) among the meshes of a world, so their levels
/// are always automatic. Keys that OMPL.app knows but qmp does not use are
/// reported in ProblemSpec::notices rather than rejected, so that the
/// published .cfg files load unchanged.
#pragma once

#include <string>

#include "qmp/problem/spec.h"

namespace qmp::problem {

/// Reads and checks `path`; mesh paths are resolved against its folder and
/// must exist.
/// @throws InputError with one line "FILE[:LINE]: [SECTION] KEY: what is wrong".
ProblemSpec loadProblemCfg(const std::string& path);

}  // namespace qmp::problem
