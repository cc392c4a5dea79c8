#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/quotientspace/QRRT.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "load_problem.h"
#include "output_file.h"
#include "progress.h"
#include "qmp/error.h"
#include "qmp/planners/qmp.h"
#include "qmp/problem/planner_factory.h"
#include "view.h"
#include "view_roadmap.h"

namespace qmp::cli {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using json = nlohmann::ordered_json;

namespace {

/// Path simplification. Each round is OMPL's vertex reduction then its
/// shortcutting (both with their default step counts, which scale with the
/// number of states); rounds repeat while one still shortens the path by
/// more than kMinGain of its length, at most kMaxRounds times. No time
/// budget, so that a seeded run gives the same path on any machine.
/// The first attempt checks motions at the planning resolution (fast), so
/// a shortcut can graze an obstacle that the finer certificate sees; the
/// second starts again from the raw path and checks motions at the
/// certificate's resolution, where the problem has one.
namespace simplification {
constexpr int kMaxRounds = 5;
constexpr double kMinGain = 1e-3;
constexpr int kAttempts = 2;
}  // namespace simplification

/// PlanArgs with the problem's defaults filled in.
struct Settings {
  std::string planner;
  double timeLimit{10.0};
  std::optional<std::uint64_t> seed;
  std::map<std::string, std::string> params;
  bool quiet{false};
  bool simplify{true};
};

/// The command line wins over the problem file, which wins over the defaults.
Settings resolve(const PlanArgs& args, const problem::Problem& problem) {
  Settings s;
  s.planner = args.planner.value_or(problem.plannerName.empty() ? "qmp" : problem.plannerName);
  s.timeLimit = args.timeLimit.value_or(problem.timeLimit > 0.0 ? problem.timeLimit : 10.0);
  if (args.seed)
    s.seed = *args.seed;
  else
    s.seed = problem.seed;
  // The file's parameters are meant for the file's planner only.
  if (!args.planner || *args.planner == problem.plannerName) s.params = problem.plannerParameters;
  for (const auto& [key, value] : parseParams(args.params)) s.params[key] = value;
  s.quiet = args.quiet;
  s.simplify = args.simplify;
  return s;
}

/// The size of one level's graph; edges unknown for QRRT's trees.
struct LevelSize {
  std::string name;
  std::size_t vertices{0};
  std::optional<std::size_t> edges;
};

struct PlanOutcome {
  std::string status;  ///< solved, timeout, invalid start, invalid goal, uncertified, ...
  std::string reason;  ///< empty when solved
  double time{0.0};
  std::optional<double> length;     ///< of the reported path (simplified if that certified)
  std::optional<double> rawLength;  ///< of the planner's path
  bool simplified{false};           ///< the reported path is the simplified one
  double simplifyTime{0.0};
  std::string simplifyNote;  ///< why the raw path is reported although simplification ran
  bool certified{false};
  double certificateResolution{0.0};
  std::vector<std::vector<double>> waypoints;
  std::vector<LevelSize> levels;
};

std::vector<LevelSize> levelSizes(const ob::PlannerPtr& planner, const problem::Problem& problem) {
  std::vector<LevelSize> sizes;
  if (auto qmp = std::dynamic_pointer_cast<planners::QMP>(planner)) {
    const std::vector<planners::LevelStats> stats = qmp->levelStats();
    for (std::size_t k = 0; k < stats.size(); ++k)
      sizes.push_back(
          {k < problem.levels.size() ? problem.levels[k].name : "level " + std::to_string(k + 1),
           stats[k].vertices, stats[k].edges});
    return sizes;
  }
  if (auto qrrt = std::dynamic_pointer_cast<og::QRRT>(planner)) {
    const std::vector<int> nodes = qrrt->getNodes();
    for (std::size_t k = 0; k < nodes.size() && k < problem.levels.size(); ++k)
      sizes.push_back({problem.levels[k].name, static_cast<std::size_t>(nodes[k]), std::nullopt});
    return sizes;
  }
  ob::PlannerData data(problem.full());
  planner->getPlannerData(data);
  sizes.push_back({problem.levels.back().name, data.numVertices(), data.numEdges()});
  return sizes;
}

std::string describeStatus(ob::PlannerStatus status) {
  switch (static_cast<ob::PlannerStatus::StatusType>(status)) {
    case ob::PlannerStatus::EXACT_SOLUTION:
      return "solved";
    case ob::PlannerStatus::TIMEOUT:
      return "timeout";
    case ob::PlannerStatus::INVALID_START:
      return "invalid start";
    case ob::PlannerStatus::INVALID_GOAL:
      return "invalid goal";
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
      return "approximate";
    default:
      return "failed";
  }
}

/// Why a state of the full robot cannot be planned from, or empty.
std::string stateProblem(const ob::SpaceInformation& si, const ob::State* state) {
  if (!si.satisfiesBounds(state)) return "out of the bounds of the configuration space";
  if (!si.isValid(state)) return "in collision";
  return {};
}

/// The planner's progress properties, which OMPL reads from another thread
/// (QMP's are atomics); QMP's per-level vertex counts are shown in level order.
std::function<void(double)> progressReporter(const std::string& name,
                                             const ob::PlannerPtr& planner) {
  const auto qmp = std::dynamic_pointer_cast<planners::QMP>(planner);
  const std::size_t levels = qmp ? qmp->levelCount() : 0;
  return [name, planner, levels](double elapsed) {
    const ob::Planner::PlannerProgressProperties& properties =
        planner->getPlannerProgressProperties();
    std::ostringstream line;
    line << "qmp plan: " << name << ", " << static_cast<int>(elapsed) << " s";
    if (levels > 0) {
      line << ", level vertices";
      for (std::size_t k = 1; k <= levels; ++k) {
        const auto it = properties.find("level" + std::to_string(k) + " vertices INTEGER");
        line << ' ' << (it != properties.end() ? it->second() : "?");
      }
    } else {
      for (const auto& [key, value] : properties)
        line << ", " << key.substr(0, key.rfind(' ')) << ' ' << value();
    }
    std::cerr << line.str() << std::endl;
  };
}

/// Shortens `path`, a certified path of the full robot, and certifies the
/// result; `path` is left unchanged if the shortened path fails.
void simplify(const problem::Problem& problem, og::PathGeometric& path, PlanOutcome& out) {
  const ompl::time::point started = ompl::time::now();
  std::string rejected;
  for (int attempt = 0; attempt < simplification::kAttempts; ++attempt) {
    // OMPL's simplifier checks motions with the path's own
    // SpaceInformation, so the path is rebuilt on the one wanted.
    const ob::SpaceInformationPtr& si = attempt > 0 && problem.certificateSi
                                            ? problem.certificateSi
                                            : problem.full();
    og::PathSimplifier simplifier(si);
    og::PathGeometric shorter(si);
    for (std::size_t i = 0; i < path.getStateCount(); ++i) shorter.append(path.getState(i));
    for (int round = 0; round < simplification::kMaxRounds; ++round) {
      const double before = shorter.length();
      simplifier.reduceVertices(shorter);
      simplifier.shortcutPath(shorter);
      if (shorter.length() >= before * (1.0 - simplification::kMinGain)) break;
    }
    const problem::Certificate cert = problem.certify(shorter);
    if (cert.valid) {
      path = std::move(shorter);
      out.simplified = true;
      break;
    }
    rejected = cert.reason;
  }
  out.simplifyTime = ompl::time::seconds(ompl::time::now() - started);
  if (!out.simplified) {
    out.simplifyNote = "the simplified path failed certification " +
                       std::to_string(simplification::kAttempts) + " times (last: " + rejected +
                       "); the raw path is reported";
  }
}

PlanOutcome plan(const Settings& args, const problem::Problem& problem,
                 const ob::PlannerPtr& planner) {
  PlanOutcome out;
  og::SimpleSetup setup(problem.full());
  const ob::ScopedState<> start = problem.startState(), goal = problem.goalState();
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(planner);

  const ob::SpaceInformation& si = *problem.full();
  if (std::string why = stateProblem(si, start.get()); !why.empty()) {
    out.status = "invalid start";
    out.reason = "the start state is " + why;
    return out;
  }
  if (std::string why = stateProblem(si, goal.get()); !why.empty()) {
    out.status = "invalid goal";
    out.reason = "the goal state is " + why;
    return out;
  }

  ob::PlannerStatus status;
  try {
    PeriodicReporter reporter(args.quiet ? nullptr : progressReporter(args.planner, planner));
    status = setup.solve(args.timeLimit);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    out.status = "error";
    out.reason = std::string("the planner failed: ") + e.what();
    return out;
  }
  out.time = setup.getLastPlanComputationTime();
  out.levels = levelSizes(planner, problem);
  out.status = describeStatus(status);

  if (status == ob::PlannerStatus::EXACT_SOLUTION && setup.haveExactSolutionPath()) {
    og::PathGeometric path = setup.getSolutionPath();
    out.rawLength = path.length();
    if (!problem.certify) {
      out.status = "uncertified";
      out.reason = "the problem has no certifier";
    } else {
      const problem::Certificate cert = problem.certify(path);
      out.certified = cert.valid;
      out.certificateResolution = cert.resolution;
      if (!cert.valid) {
        out.status = "uncertified";
        out.reason = "the path failed certification: " + cert.reason;
      } else if (args.simplify) {
        simplify(problem, path, out);
      }
    }
    out.length = path.length();
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      std::vector<double> reals;
      si.getStateSpace()->copyToReals(reals, path.getState(i));
      out.waypoints.push_back(std::move(reals));
    }
    return out;
  }

  const auto qmp = std::dynamic_pointer_cast<planners::QMP>(planner);
  if (qmp && !qmp->failureReason().empty()) {
    out.reason = qmp->failureReason();
  } else if (status == ob::PlannerStatus::TIMEOUT) {
    std::ostringstream why;
    why << "no path found within " << args.timeLimit << " s";
    out.reason = why.str();
  } else if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    out.reason = "only an approximate solution was found within the time limit";
  } else {
    out.reason = std::string("the planner returned ") + status.asString();
  }
  if (out.status == "solved") out.status = "failed";  // EXACT_SOLUTION without a path
  return out;
}

json toJson(const Settings& args, const problem::Problem& problem, const PlanOutcome& out) {
  json levels = json::array();
  for (const LevelSize& l : out.levels)
    levels.push_back({{"name", l.name},
                      {"vertices", l.vertices},
                      {"edges", l.edges ? json(*l.edges) : json(nullptr)}});
  json doc = {{"status", out.status},
              {"planner", args.planner},
              {"problem", problem.name},
              {"problem_file", problem.sourcePath.empty()
                                   ? json(nullptr)
                                   : json(std::filesystem::absolute(problem.sourcePath).string())},
              {"seed", args.seed ? *args.seed : std::uint64_t{ompl::RNG::getSeed()}},
              {"time", out.time},
              {"length", out.length ? json(*out.length) : json(nullptr)},
              {"raw_length", out.rawLength ? json(*out.rawLength) : json(nullptr)},
              {"simplified", out.simplified},
              {"simplify_time", out.simplifyTime},
              {"certified", out.certified},
              {"certificate_resolution", out.certificateResolution},
              {"coordinates", problem.coordinateNames},
              {"waypoints", out.waypoints},
              {"levels", levels}};
  if (!out.reason.empty()) doc["reason"] = out.reason;
  if (!out.simplifyNote.empty()) doc["simplify_note"] = out.simplifyNote;
  return doc;
}

std::string summaryLine(const Settings& args, const PlanOutcome& out) {
  char numbers[128];
  std::ostringstream line;
  line << args.planner << ": " << out.status;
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
    for (const LevelSize& l : out.levels) line << ' ' << l.name << '=' << l.vertices;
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

int runPlan(const PlanArgs& planArgs) {
  LoadOptions loadOptions;
  loadOptions.packagePath = planArgs.packagePath;
  const problem::Problem problem = loadProblem(planArgs.problem, loadOptions);
  if (!planArgs.quiet)
    for (const std::string& notice : problem.notices) std::cerr << "qmp: note: " << notice << '\n';
  const Settings args = resolve(planArgs, problem);
  problem::PlannerOptions options;
  // A file's seed comes after the problem's RNGs exist: it reseeds QMP's own
  // RNG only (main seeds ompl::RNG from --seed before loading).
  if (args.seed) options.seed = static_cast<std::uint_fast32_t>(*args.seed);
  options.params = args.params;
  const ob::PlannerPtr planner = problem::makePlanner(args.planner, problem, options);

  // Opened before planning, so that a bad path fails before a long run.
  std::optional<OutputFile> file;
  if (!planArgs.output.empty()) file.emplace(planArgs.output, "the path");
  if (!planArgs.view.empty()) requireViewer(&problem);
  const PlanOutcome out = plan(args, problem, planner);
  json doc = toJson(args, problem, out);
  if (planArgs.roadmap) addRoadmaps(doc, *planner, problem);
  // Names with bytes that are not UTF-8 (a file name) are written with U+FFFD.
  if (file) file->commit(doc.dump(2, ' ', false, json::error_handler_t::replace) + '\n');
  if (!planArgs.view.empty()) writeViewHtml(problem, doc, planArgs.view);
  std::cout << summaryLine(args, out) << std::endl;
  if (!out.simplifyNote.empty() && !args.quiet)
    std::cerr << "qmp plan: note: " << out.simplifyNote << std::endl;
  const bool solved = out.status == "solved" && out.certified;
  if (!solved) std::cerr << "qmp plan: not solved: " << out.reason << std::endl;
  return solved ? 0 : 1;
}

}  // namespace qmp::cli
