// `qmp plan`: the arguments resolved into a problem::PlanRequest, the
// query run by problem::plan (plan.h), and its result written as JSON.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "load_problem.h"
#include "output_file.h"
#include "qmp/error.h"
#include "qmp/problem/plan.h"
#include "qmp/view/roadmap.h"
#include "qmp/view/view.h"

namespace qmp::cli {

using json = nlohmann::ordered_json;

namespace {

problem::PlanRequest requestOf(const PlanArgs& args) {
  problem::PlanRequest request;
  request.planner = args.planner;
  request.timeLimit = args.timeLimit;
  if (args.seed) request.seed = *args.seed;
  request.params = parseParams(args.params);
  request.simplify = args.simplify;
  if (!args.quiet)
    request.progress = [](const std::string& line) {
      std::cerr << "qmp plan: " << line << std::endl;
    };
  return request;
}

json toJson(const problem::Problem& problem, const problem::PlanResult& out) {
  json levels = json::array();
  for (const problem::LevelStatistics& l : out.levels)
    levels.push_back({{"name", l.name},
                      {"vertices", l.vertices},
                      {"edges", l.edges ? json(*l.edges) : json(nullptr)}});
  json doc = {{"status", out.status},
              {"planner", out.planner},
              {"problem", problem.name},
              {"problem_file", problem.sourcePath.empty()
                                   ? json(nullptr)
                                   : json(std::filesystem::absolute(problem.sourcePath).string())},
              {"seed", out.seed},
              {"time", out.time},
              {"length", out.length ? json(*out.length) : json(nullptr)},
              {"raw_length", out.rawLength ? json(*out.rawLength) : json(nullptr)},
              {"simplified", out.simplified},
              {"simplify_time", out.simplifyTime},
              {"certified", out.certified},
              {"certificate_resolution", out.certificateResolution},
              {"coordinates", problem.coordinateNames},
              {"waypoints", out.path},
              {"levels", levels}};
  if (!out.reason.empty()) doc["reason"] = out.reason;
  if (!out.simplifyNote.empty()) doc["simplify_note"] = out.simplifyNote;
  return doc;
}

std::string summaryLine(const problem::PlanResult& out) {
  char numbers[128];
  std::ostringstream line;
  line << out.planner << ": " << out.status;
  std::snprintf(numbers, sizeof numbers, " in %.3f s", out.time);
  line << numbers;
  if (out.length) {
    std::snprintf(numbers, sizeof numbers, ", path length %.4g (raw %.4g", *out.length,
                  out.rawLength.value_or(*out.length));
    line << numbers;
    if (out.simplified) {
      std::snprintf(numbers, sizeof numbers, ", simplified in %.3f s)", out.simplifyTime);
      line << numbers;
    } else {
      line << (out.simplifyNote.empty() ? ", not simplified)" : ", simplified path rejected)");
    }
  }
  if (out.certified) {
    std::snprintf(numbers, sizeof numbers, ", certified at %.3g m", out.certificateResolution);
    line << numbers;
  }
  if (!out.levels.empty()) {
    line << (out.levels.size() > 1 ? ", level vertices:" : ", vertices:");
    for (const problem::LevelStatistics& l : out.levels) line << ' ' << l.name << '=' << l.vertices;
  }
  return line.str();
}

}  // namespace

std::map<std::string, std::string> parseParams(const std::vector<std::string>& params) {
  std::map<std::string, std::string> parsed;
  for (const std::string& p : params) {
    const std::size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--param '" + p + "': expected KEY=VALUE");
    if (!parsed.emplace(p.substr(0, eq), p.substr(eq + 1)).second)
      throw InputError("--param '" + p.substr(0, eq) + "' is given twice");
  }
  return parsed;
}

int runPlan(const PlanArgs& args) {
  LoadOptions loadOptions;
  loadOptions.packagePath = args.packagePath;
  const problem::Problem problem = loadProblem(args.problem, loadOptions);
  if (!args.quiet)
    for (const std::string& notice : problem.notices) std::cerr << "qmp: note: " << notice << '\n';
  const problem::PlanRequest request = requestOf(args);

  // Opened before planning, so that a bad path fails before a long run.
  std::optional<OutputFile> file;
  if (!args.output.empty()) file.emplace(args.output, "the path");
  if (!args.view.empty()) view::requireViewer(&problem);
  const problem::PlanResult out = problem::plan(problem, request);
  json doc = toJson(problem, out);
  if (args.roadmap) view::addRoadmaps(doc, *out.plannerObject, problem);
  // Names with bytes that are not UTF-8 (a file name) are written with U+FFFD.
  if (file) file->commit(doc.dump(2, ' ', false, json::error_handler_t::replace) + '\n');
  if (!args.view.empty()) view::writeViewHtml(problem, doc, args.view);
  std::cout << summaryLine(out) << std::endl;
  if (!out.simplifyNote.empty() && !args.quiet)
    std::cerr << "qmp plan: note: " << out.simplifyNote << std::endl;
  if (!out.solved()) std::cerr << "qmp plan: not solved: " << out.reason << std::endl;
  return out.solved() ? 0 : 1;
}

}  // namespace qmp::cli
