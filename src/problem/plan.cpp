#include "qmp/problem/plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/quotientspace/QRRT.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include "periodic_reporter.h"
#include "plan_detail.h"
#include "qmp/error.h"
#include "qmp/planners/qmp.h"
#include "qmp/problem/limits.h"
#include "qmp/problem/planner_factory.h"
#include "qmp/problem/state_check.h"
#include "qmp/spaces/motion_stop.h"

namespace qmp::problem {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// Path simplification. Each round is OMPL's vertex reduction then its
/// shortcutting (both with their default step counts, which scale with the
/// number of states); rounds repeat while one still shortens the path by
/// more than kMinGain of its length, at most kMaxRounds times. The
/// simplifier's RNG is seeded from the query's seed, and the time limit is
/// looked at only between steps, so that a seeded run that has time left
/// gives the same path on any machine.
/// The first attempt checks motions at the planning resolution (fast), so
/// a shortcut can graze an obstacle that the finer certificate sees; the
/// second starts again from the raw path and checks motions at the
/// certificate's resolution, where the problem has one.
namespace simplification {
constexpr int kMaxRounds = 5;
constexpr double kMinGain = 1e-3;
constexpr int kAttempts = 2;
}  // namespace simplification

/// Longer time limits are cut to this, which keeps the clock arithmetic finite.
constexpr double kMaxTimeLimit = 1e9;

using Clock = std::chrono::steady_clock;

/// The end of the query's time limit, or an earlier stop asked by `cancel`.
class Deadline {
 public:
  Deadline(double seconds, std::function<bool()> cancel, Clock::time_point origin = Clock::now())
      : end_(origin + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(std::min(seconds, kMaxTimeLimit)))),
        cancel_(std::move(cancel)) {}
  bool reached() const { return Clock::now() >= end_ || (cancel_ && cancel_()); }
  Certifier::Stop stop() const {
    return [end = end_, cancel = cancel_] { return Clock::now() >= end || (cancel && cancel()); };
  }
  ob::PlannerTerminationCondition ptc() const { return ob::PlannerTerminationCondition(stop()); }

 private:
  Clock::time_point end_;
  std::function<bool()> cancel_;
};

/// OMPL's simplifier with its RNG seeded, so that its shortcuts repeat.
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::optional<std::uint64_t> seed)
      : og::PathSimplifier(si) {
    if (seed) rng_.setLocalSeed(omplSeed(*seed));
  }
};

/// The request with the problem file's settings and the defaults filled in.
struct Settings {
  std::string planner;
  double timeLimit{10.0};
  std::optional<std::uint64_t> seed;
  std::map<std::string, std::string> params;
};

/// The request wins over the problem file, which wins over the defaults.
Settings resolve(const PlanRequest& request, const Problem& problem) {
  Settings s;
  s.planner = request.planner.value_or(problem.plannerName.empty() ? "qmp" : problem.plannerName);
  s.timeLimit = request.timeLimit.value_or(problem.timeLimit > 0.0 ? problem.timeLimit : 10.0);
  if (!(s.timeLimit > 0.0) || !std::isfinite(s.timeLimit)) {
    std::ostringstream msg;
    msg << "plan: the time limit must be a positive number of seconds, got " << s.timeLimit;
    throw InputError(msg.str());
  }
  s.seed = request.seed ? request.seed : problem.seed;
  // The file's parameters are meant for the file's planner only.
  if (!request.planner || *request.planner == problem.plannerName)
    s.params = problem.plannerParameters;
  for (const auto& [key, value] : request.params) s.params[key] = value;
  return s;
}

std::vector<LevelStatistics> levelSizes(const ob::PlannerPtr& planner, const Problem& problem) {
  std::vector<LevelStatistics> sizes;
  if (auto qmp = std::dynamic_pointer_cast<planners::QMP>(planner)) {
    const std::vector<planners::LevelStats> stats = qmp->levelStats();
    for (std::size_t k = 0; k < stats.size(); ++k)
      sizes.push_back(
          {k < problem.levels.size() ? problem.levels[k].name : "level " + std::to_string(k + 1),
           stats[k].vertices, stats[k].edges});
    return sizes;
  }
  // PRM and PRM* count their roadmap; copying it into PlannerData takes
  // long once it is large.
  if (auto prm = std::dynamic_pointer_cast<og::PRM>(planner)) {
    sizes.push_back({problem.levels.back().name, static_cast<std::size_t>(prm->milestoneCount()),
                     static_cast<std::size_t>(prm->edgeCount())});
    return sizes;
  }
  if (auto qrrt = std::dynamic_pointer_cast<og::QRRT>(planner)) {
    const std::vector<int> nodes = qrrt->getNodes();
    for (std::size_t k = 0; k < nodes.size() && k < problem.levels.size(); ++k)
      sizes.push_back({problem.levels[k].name, static_cast<std::size_t>(nodes[k]), std::nullopt});
    return sizes;
  }
  if (const auto size = graphSize(planner)) {  // without copying the roadmap
    sizes.push_back({problem.levels.back().name, size->first, size->second});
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

/// The planner's progress properties, which OMPL reads from another thread
/// (QMP's are atomics); QMP's per-level vertex counts are shown in level order.
std::function<void(double)> progressReporter(const PlanRequest& request, const std::string& name,
                                             const ob::PlannerPtr& planner) {
  if (!request.progress) return nullptr;
  const auto qmp = std::dynamic_pointer_cast<planners::QMP>(planner);
  const std::size_t levels = qmp ? qmp->levelCount() : 0;
  return [name, planner, levels, report = request.progress](double elapsed) {
    const ob::Planner::PlannerProgressProperties& properties =
        planner->getPlannerProgressProperties();
    std::ostringstream line;
    line << name << ", " << static_cast<int>(elapsed) << " s";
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
    report(line.str());
  };
}

/// `path` with its states copied onto `si`: OMPL's simplifier checks
/// motions with the path's own SpaceInformation.
og::PathGeometric copyOnto(const og::PathGeometric& path, const ob::SpaceInformationPtr& si) {
  og::PathGeometric copy(si);
  for (std::size_t i = 0; i < path.getStateCount(); ++i) copy.append(path.getState(i));
  return copy;
}

/// Shortens `path` in rounds until they gain little or the time is up;
/// returns false if the time limit cut it short.
bool shorten(SeededSimplifier& simplifier, og::PathGeometric& path, const Deadline& deadline) {
  for (int round = 0; round < simplification::kMaxRounds; ++round) {
    if (deadline.reached()) return false;
    const double before = path.length();
    simplifier.reduceVertices(path);
    if (deadline.reached()) return false;
    simplifier.shortcutPath(path);
    if (path.length() >= before * (1.0 - simplification::kMinGain)) break;
  }
  return true;
}

/// Shortens `path`, a certified path of the full robot, and certifies the
/// result; `path` is left unchanged if the shortened path fails or the
/// time runs out before a shorter path is certified.
void simplify(const Problem& problem, const Settings& settings, const Deadline& deadline,
              og::PathGeometric& path, PlanResult& out) {
  const ompl::time::point started = ompl::time::now();
  std::string rejected;
  bool outOfTime = false;
  for (int attempt = 0; attempt < simplification::kAttempts && !outOfTime; ++attempt) {
    const ob::SpaceInformationPtr& si =
        attempt > 0 && problem.certificateSi ? problem.certificateSi : problem.full();
    SeededSimplifier simplifier(si, settings.seed);
    og::PathGeometric shorter = copyOnto(path, si);
    if (!shorten(simplifier, shorter, deadline)) {
      outOfTime = true;
      break;
    }
    const Certificate cert = problem.certify(shorter, deadline.stop());
    if (cert.valid) {
      path = std::move(shorter);
      out.simplified = true;
      break;
    }
    outOfTime = cert.stopped;
    rejected = cert.reason;
  }
  out.simplifyTime = ompl::time::seconds(ompl::time::now() - started);
  if (outOfTime) {
    out.simplifyNote =
        "simplification stopped at the time limit before a shorter path was "
        "certified; the raw path is reported";
  } else if (!out.simplified) {
    out.simplifyNote = "the simplified path failed certification " +
                       std::to_string(simplification::kAttempts) + " times (last: " + rejected +
                       "); the raw path is reported";
  }
}

std::vector<std::vector<double>> waypoints(const og::PathGeometric& path) {
  std::vector<std::vector<double>> reals(path.getStateCount());
  const ob::StateSpacePtr& space = path.getSpaceInformation()->getStateSpace();
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    space->copyToReals(reals[i], path.getState(i));
  return reals;
}

/// Certifies and simplifies the planner's exact solution.
void finishPath(const Problem& problem, const Settings& settings, bool simplifyPath,
                const Deadline& deadline, og::PathGeometric path, PlanResult& out) {
  out.rawPath = waypoints(path);
  out.rawLength = path.length();
  if (!problem.certify) {
    out.status = "uncertified";
    out.reason = "the problem has no certifier";
  } else {
    const Certificate cert = problem.certify(path, deadline.stop());
    out.certified = cert.valid;
    out.certificateResolution = cert.resolution;
    if (cert.stopped) {
      out.status = "uncertified";
      out.reason = "time limit reached during certification (" + cert.reason + ")";
    } else if (!cert.valid) {
      out.status = "uncertified";
      out.reason = "the path failed certification: " + cert.reason;
    } else if (simplifyPath) {
      simplify(problem, settings, deadline, path, out);
    }
  }
  out.length = path.length();
  out.path = out.simplified ? waypoints(path) : out.rawPath;
}

/// Why the planner found no exact path, in words.
std::string failureReason(const ob::PlannerPtr& planner, ob::PlannerStatus status,
                          double timeLimit) {
  const auto qmp = std::dynamic_pointer_cast<planners::QMP>(planner);
  if (qmp && !qmp->failureReason().empty()) return qmp->failureReason();
  if (status == ob::PlannerStatus::TIMEOUT) {
    std::ostringstream why;
    why << "no path found within " << timeLimit << " s";
    return why.str();
  }
  if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
    return "only an approximate solution was found within the time limit";
  return std::string("the planner returned ") + status.asString();
}

/// The start and goal, checked as the problem builder checks a file's.
bool checkEnds(const Problem& problem, PlanResult& out) {
  const ob::SpaceInformation& si = *problem.full();
  if (std::string why = stateProblem(si, problem.startState().get()); !why.empty()) {
    out.status = "invalid start";
    out.reason = "the start state is " + why;
    return false;
  }
  if (std::string why = stateProblem(si, problem.goalState().get()); !why.empty()) {
    out.status = "invalid goal";
    out.reason = "the goal state is " + why;
    return false;
  }
  return true;
}

}  // namespace

namespace detail {

PlanResult planWith(const Problem& problem, const PlanRequest& request, ob::PlannerPtr& planner,
                    const std::function<bool()>& cancel) {
  const Settings settings = resolve(request, problem);
  const Clock::time_point origin = request.startedAt.value_or(Clock::now());
  const Deadline deadline(settings.timeLimit, cancel, origin);
  PlanResult out;
  out.planner = settings.planner;
  out.timeLimit = settings.timeLimit;
  out.seed = settings.seed ? *settings.seed : std::uint64_t{ompl::RNG::getSeed()};

  if (planner) {
    planner->clearQuery();
  } else {
    PlannerOptions options;
    if (settings.seed) options.seed = static_cast<std::uint_fast32_t>(*settings.seed);
    options.params = settings.params;
    planner = makePlanner(settings.planner, problem, options);
  }
  out.plannerObject = planner;
  if (!checkEnds(problem, out)) return out;
  // Every motion check of the query (planning, the certificate's, the
  // simplifier's) ends at the deadline, also one of a long motion.
  std::vector<ob::SpaceInformationPtr> checked = problem.levelSpaces();
  checked.push_back(problem.certificateSi);
  const spaces::StopScope stop(checked, deadline.stop());

  og::SimpleSetup setup(problem.full());
  setup.setStartAndGoalStates(problem.startState(), problem.goalState());
  setup.setPlanner(planner);
  // A planner that improves its path until the time is up leaves a share
  // of the limit to certify (and simplify) the path it ends with.
  const Deadline planning = runsToTimeLimit(*planner)
                                ? Deadline(planningTime(settings.timeLimit), cancel, origin)
                                : deadline;
  ob::PlannerStatus status;
  try {
    detail::PeriodicReporter reporter(progressReporter(request, settings.planner, planner));
    status = setup.solve(planning.ptc());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    out.status = "error";
    out.reason = std::string("the planner failed: ") + e.what();
    return out;
  }
  out.time = setup.getLastPlanComputationTime();
  out.status = describeStatus(status);

  // The path first: the roadmap's size is a report, outside the time limit.
  if (status == ob::PlannerStatus::EXACT_SOLUTION && setup.haveExactSolutionPath()) {
    finishPath(problem, settings, request.simplify, deadline, setup.getSolutionPath(), out);
    out.levels = levelSizes(planner, problem);
    return out;
  }
  out.levels = levelSizes(planner, problem);
  out.reason = failureReason(planner, status, settings.timeLimit);
  if (out.status == "solved") out.status = "failed";  // EXACT_SOLUTION without a path
  return out;
}

}  // namespace detail

PlanResult plan(const Problem& problem, const PlanRequest& request) {
  if (request.threads > 1)
    throw InputError(
        "plan: threads > 1 races planners on copies of the problem; call planRace "
        "(qmp/problem/race.h) with a way to build them");
  ob::PlannerPtr planner;
  return detail::planWith(problem, request, planner, request.cancel);
}

}  // namespace qmp::problem
