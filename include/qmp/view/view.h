/// @file
/// @brief One self-contained HTML page that shows the robot moving along a
/// planned path through its world, with the ghosts of its start and goal
/// and each level's roadmap (`qmp view`, `qmp plan --view`, qmp.write_view).
///
/// The page embeds everything it draws (meshes as binary base64) and
/// three.js itself, so it opens offline. Built-in problems have no robot
/// or world to draw, so they are refused with an InputError. What the page
/// draws is computed by pageData (scene.h); roadmap.h adds the levels'
/// roadmaps to a plan's JSON document.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "qmp/problem/problem.h"

namespace qmp::view {

/// False when qmp was built without the viewer (no npm at build time).
bool viewerAvailable();

/// @throws InputError if this qmp was built without the viewer, or if
/// `problem` is given and has nothing to draw (a built-in problem); call it
/// before a long plan whose page would be lost.
void requireViewer(const problem::Problem* problem = nullptr);

/// The page for `planDoc` (the JSON document of `qmp plan`: `waypoints`,
/// `levels` with their `roadmap` if planned with --roadmap, `planner`...)
/// on `problem`. `source` names the document in error messages. Problems
/// that do not stop drawing (a visual mesh that cannot be read) are
/// appended to `warnings`, or written to stderr if it is null.
/// @throws InputError for a built-in problem, a document that does not fit
/// the problem, or no viewer in this build.
std::string viewHtml(const problem::Problem& problem, const nlohmann::json& planDoc,
                     const std::string& source = "the plan's result",
                     std::vector<std::string>* warnings = nullptr);

/// Writes viewHtml(problem, planDoc, source, warnings) to `outHtml`, in
/// full or not at all (a temporary file beside it, renamed over it).
/// @throws InputError as viewHtml, and for a file that cannot be written.
void writeViewHtml(const problem::Problem& problem, const nlohmann::json& planDoc,
                   const std::string& outHtml, const std::string& source = "the plan's result",
                   std::vector<std::string>* warnings = nullptr);

}  // namespace qmp::view
