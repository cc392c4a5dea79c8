/// @file
/// @brief `qmp view`, and `qmp plan --view`: one self-contained HTML page
/// that shows the robot moving along the planned path through its world,
/// with the ghosts of its start and goal and each level's roadmap.
///
/// The page embeds everything it draws (meshes as binary base64) and
/// three.js itself, so it opens offline. Built-in problems have no robot
/// or world to draw, so they are refused with an InputError.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "qmp/problem/problem.h"

namespace qmp::cli {

/// @throws InputError if this qmp was built without the viewer (no npm at
/// build time), or if `problem` is given and has nothing to draw (a
/// built-in problem); call it before a long plan whose page would be lost.
void requireViewer(const problem::Problem* problem = nullptr);

/// Writes the page for `result` (the JSON document of `qmp plan`, with the
/// levels' `roadmap` if it was planned with --roadmap) on `problem`.
/// @throws InputError for a built-in problem, a result that does not fit
/// the problem, a file that cannot be written, or no viewer in this build.
void writeViewHtml(const problem::Problem& problem, const nlohmann::json& result,
                   const std::string& outHtml);

/// `qmp view RESULT.json -o OUT.html`: reads the result, loads the problem
/// file it names (`problem_file`, else `problem`; or `problemPath` if not
/// empty) and writes the page. Returns 0.
/// @throws InputError as writeViewHtml, and for a result that cannot be
/// read or whose problem file cannot be found.
int runView(const std::string& resultJson, const std::string& outHtml,
            const std::string& problemPath = "");

}  // namespace qmp::cli
