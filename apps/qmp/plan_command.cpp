// `qmp plan`: the arguments resolved into a problem::PlanRequest, the
// query run by problem::plan (plan.h), and its result written as JSON.
#include <chrono>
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
#include "qmp/problem/process_start.h"
#include "qmp/problem/queries.h"
#include "qmp/problem/race.h"
#include "qmp/view/roadmap.h"
#include "qmp/view/view.h"

namespace qmp::cli {

using json = nlohmann::ordered_json;

namespace {

/// Static initialisation, where the process start is unknown.
const std::chrono::steady_clock::time_point kStaticInit = std::chrono::steady_clock::now();

problem::PlanRequest requestOf(const PlanArgs& args) {
  problem::PlanRequest request;
  request.planner = args.planner;
  request.timeLimit = args.timeLimit;
  if (args.seed) request.seed = *args.seed;
  request.params = parseParams(args.params);
  request.simplify = args.simplify;
  request.threads = args.threads;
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
  if (out.threads > 1) {
    doc["threads"] = out.threads;
    doc["winner"] = out.winner;
  }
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
  if (out.certified && out.certificateResolution == 0.0) {
    line << ", certified exactly";  // an exact certificate has no resolution
  } else if (out.certified) {
    std::snprintf(numbers, sizeof numbers, ", certified at %.3g m", out.certificateResolution);
    line << numbers;
  }
  if (out.threads > 1)
    line << ", racer " << out.winner << " of " << out.threads << " (seed " << out.seed << ")";
  if (!out.levels.empty()) {
    line << (out.levels.size() > 1 ? ", level vertices:" : ", vertices:");
    for (const problem::LevelStatistics& l : out.levels) line << ' ' << l.name << '=' << l.vertices;
  }
  return line.str();
}

/// `qmp plan --queries FILE`: one JSON with a result per query.
int runQueries(const PlanArgs& args, const problem::Problem& problem,
               const problem::PlanRequest& request) {
  if (args.threads > 1) throw InputError("--threads cannot be combined with --queries");
  if (!args.view.empty()) throw InputError("--view cannot be combined with --queries");
  const std::vector<problem::Query> queries = problem::readQueries(args.queries, problem);
  std::ofstream file;
  if (!args.output.empty()) {
    file.open(args.output);
    if (!file) throw InputError("cannot write the paths to '" + args.output + "'");
  }
  problem::QueriesOptions options;
  options.reusePlanner = !args.freshPlanner;
  const std::vector<problem::PlanResult> results =
      problem::planQueries(problem, queries, request, options);
  json list = json::array();
  std::size_t solved = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    json entry = {
        {"name", queries[i].name}, {"start", queries[i].start}, {"goal", queries[i].goal}};
    entry.update(toJson(problem, results[i]));
    list.push_back(std::move(entry));
    solved += results[i].solved() ? 1 : 0;
    std::cout << queries[i].name << ": " << summaryLine(results[i]) << std::endl;
    if (!results[i].solved())
      std::cerr << "qmp plan: " << queries[i].name << " not solved: " << results[i].reason
                << std::endl;
  }
  // The planner after the last query that planned holds the roadmaps (all of
  // them when kept); they go into that query's levels.
  if (args.roadmap)
    for (std::size_t i = results.size(); i-- > 0;)
      if (!results[i].levels.empty()) {
        view::addRoadmaps(list[i], *results[i].plannerObject, problem);
        break;
      }
  json doc = {{"problem", problem.name},
              {"queries_file", std::filesystem::absolute(args.queries).string()},
              {"planner", results.front().planner},
              {"time_limit_per_query", results.front().timeLimit},
              {"reuse_planner", options.reusePlanner},
              {"solved", solved},
              {"count", results.size()},
              {"queries", list}};
  if (file.is_open() && !(file << doc.dump(2) << '\n' << std::flush))
    throw InputError("cannot write the paths to '" + args.output + "'");
  std::cout << "queries: " << solved << " of " << results.size() << " solved" << std::endl;
  return solved == results.size() ? 0 : 1;
}

}  // namespace

std::chrono::steady_clock::time_point limitOrigin() {
  static const std::chrono::steady_clock::time_point origin =
      problem::processStart(kStaticInit) - kExitReserve;
  return origin;
}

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
  problem::PlanRequest request = requestOf(args);
  if (!args.queries.empty()) return runQueries(args, problem, request);
  request.startedAt = limitOrigin();

  // Opened before planning, so that a bad path fails before a long run.
  std::optional<OutputFile> file;
  if (!args.output.empty()) file.emplace(args.output, "the path");
  if (!args.view.empty()) view::requireViewer(&problem);
  // Each racer beyond the first plans on its own copy, loaded again.
  const problem::PlanResult out = problem::planRace(
      problem, [&] { return loadProblem(args.problem, loadOptions); }, request);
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
