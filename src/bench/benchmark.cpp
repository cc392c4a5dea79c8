#include "qmp/bench/benchmark.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <utility>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/RandomNumbers.h>
#include <nlohmann/json.hpp>

#include "qmp/error.h"
#include "qmp/problem/planner_factory.h"

namespace qmp::bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace {

// Keys of ompl::tools::Benchmark's per-run properties (OMPL 1.5).
const char* const kTimeKey = "time REAL";
const char* const kSolvedKey = "solved BOOLEAN";
const char* const kLengthKey = "solution length REAL";
const char* const kSimplifiedLengthKey = "simplified solution length REAL";
// Added by the post-run event; "BOOLEAN"/"REAL" keep the log parseable.
const char* const kCertifiedKey = "certified BOOLEAN";
const char* const kResolutionKey = "certificate resolution REAL";

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::optional<double> readReal(const ot::Benchmark::RunProperties& run, const char* key) {
  const auto it = run.find(key);
  if (it == run.end() || it->second.empty()) return std::nullopt;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return std::nullopt;  // "nan"/"inf" from a failed measurement
  }
}

bool readBool(const ot::Benchmark::RunProperties& run, const char* key) {
  const auto it = run.find(key);
  return it != run.end() && (it->second == "1" || it->second == "true");
}

void validate(const BenchOptions& options) {
  if (options.planners.empty()) throw InputError("bench: no planners to benchmark");
  if (options.runs == 0) throw InputError("bench: the number of runs must be at least 1");
  if (!(options.timeLimit > 0.0) || !std::isfinite(options.timeLimit))
    throw InputError("bench: the time limit must be a positive number of seconds");
  if (options.seed && *options.seed == 0)
    throw InputError("bench: the seed must be positive (OMPL ignores seed 0)");
  std::set<std::string> seen;
  for (const std::string& name : options.planners)
    if (!seen.insert(name).second)
      throw InputError("bench: planner '" + name + "' is listed twice");
}

/// Summarizes one planner's recorded runs; unsolved runs count as the limit.
PlannerSummary summarize(const std::string& name, const ot::Benchmark::PlannerExperiment& exp,
                         const BenchOptions& options) {
  PlannerSummary s;
  s.name = name;
  std::vector<double> solvedLengths;
  for (const auto& run : exp.runs) {
    ++s.runs;
    const bool solved = readBool(run, kSolvedKey);
    double time = readReal(run, kTimeKey).value_or(options.timeLimit);
    std::optional<double> length;
    if (solved) {
      ++s.solved;
      if (options.simplify) length = readReal(run, kSimplifiedLengthKey);
      if (!length) length = readReal(run, kLengthKey);
      if (length) solvedLengths.push_back(*length);
    } else {
      time = options.timeLimit;
    }
    s.times.push_back(time);
    s.lengths.push_back(length);
  }
  s.median_time = median(s.times);
  if (!solvedLengths.empty()) s.median_path_length = median(solvedLengths);
  return s;
}

/// SpaceInformation::setup() copies its state space's parameters, and those
/// of a projection ("projection.cellsize.0", ...) are getters bound to the
/// projection object. StateSpace::setup() registers new projections in place
/// of the old ones (RealVectorStateSpace draws a new random one each time), so
/// once a second SpaceInformation on the same space is set up (a certifier's,
/// a planner's), the first one's copies read freed projections, and
/// ompl::tools::Benchmark reads them: SimpleSetup::print before the runs,
/// ParamSet::getParams before each planner's runs. Copying the space's current
/// parameters again, as SpaceInformation::setup() does, binds them to the
/// live projections.
void refreshParams(const ob::SpaceInformationPtr& si) {
  if (!si) return;
  ob::ParamSet& params = si->params();
  params.clear();
  params.include(si->getStateSpace()->params());
}

void writeFile(const std::string& path, const std::string& what,
               const std::function<bool(std::ostream&)>& write) {
  std::ofstream out(path);
  if (!out || !write(out) || !out.flush())
    throw InputError("cannot write " + what + " '" + path + "'");
}

}  // namespace

BenchResult runBenchmark(const problem::Problem& problem, const BenchOptions& options) {
  validate(options);
  if (options.seed && *options.seed != ompl::RNG::getSeed()) ompl::RNG::setSeed(*options.seed);

  // Planners first, so that a bad name or parameter fails before any run.
  std::vector<ob::PlannerPtr> planners;
  for (const std::string& name : options.planners) {
    problem::PlannerOptions po;
    if (name == "qmp") po.params = options.qmpParams;
    planners.push_back(problem::makePlanner(name, problem, po));
  }

  og::SimpleSetup setup(problem.full());
  setup.setStartAndGoalStates(problem.startState(), problem.goalState());
  // The problem's certifier, or a planner's constructor, may have set up a
  // second SpaceInformation on a level's space. The planners' setup() inside
  // Benchmark leaves set-up spaces alone. (Setting the planners up here first
  // would break QRRT: Benchmark then hands it the problem definition again,
  // and OMPL's QRRT, once set up, keeps a pointer into the first one.)
  for (const auto& level : problem.levels) refreshParams(level.si);
  for (const ob::PlannerPtr& p : planners) refreshParams(p->getSpaceInformation());
  ot::Benchmark benchmark(setup, problem.name);
  for (const ob::PlannerPtr& p : planners) benchmark.addPlanner(p);
  // A planner's runs may set up a space again; Benchmark reads the next
  // planner's parameters right after this event.
  benchmark.setPlannerSwitchEvent([&problem](const ob::PlannerPtr& planner) {
    refreshParams(problem.full());
    refreshParams(planner->getSpaceInformation());
  });

  std::vector<unsigned> finished(planners.size(), 0), uncertified(planners.size(), 0);
  std::vector<std::vector<std::string>> notes(planners.size());
  benchmark.setPostRunEvent([&](const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) {
    const auto index = static_cast<unsigned>(std::find(planners.begin(), planners.end(), planner) -
                                             planners.begin());
    if (index >= planners.size()) return;
    const unsigned runIndex = finished[index]++;
    bool solved = readBool(run, kSolvedKey);
    if (solved && problem.certify) {
      const auto path = std::dynamic_pointer_cast<og::PathGeometric>(
          planner->getProblemDefinition()->getSolutionPath());
      const problem::Certificate cert =
          path ? problem.certify(*path) : problem::Certificate{false, 0.0, 0, "no geometric path"};
      run[kCertifiedKey] = cert.valid ? "1" : "0";
      run[kResolutionKey] = std::to_string(cert.resolution);
      if (!cert.valid) {
        solved = false;
        run[kSolvedKey] = "0";
        ++uncertified[index];
        notes[index].push_back("run " + std::to_string(runIndex) +
                               ": path failed certification: " + cert.reason);
      }
    }
    if (!options.quiet && options.progress) {
      BenchProgress progress;
      progress.planner = options.planners[index];
      progress.run = runIndex + 1;
      progress.runs = options.runs;
      progress.plannerIndex = index;
      progress.planners = static_cast<unsigned>(planners.size());
      progress.solved = solved;
      options.progress(progress);
    }
  });

  ot::Benchmark::Request request(options.timeLimit, 4096.0, options.runs);
  request.displayProgress = false;    // it writes to std::cout
  request.saveConsoleOutput = false;  // it writes a file into the working directory
  request.simplify = options.simplify;
  benchmark.benchmark(request);

  const ot::Benchmark::CompleteExperiment& exp = benchmark.getRecordedExperimentData();
  BenchResult result;
  result.problem = problem.name;
  result.timeLimit = options.timeLimit;
  result.seed = static_cast<unsigned>(exp.seed);
  for (std::size_t i = 0; i < planners.size(); ++i) {
    PlannerSummary s;
    if (i < exp.planners.size())
      s = summarize(options.planners[i], exp.planners[i], options);
    else
      s.name = options.planners[i];
    s.uncertified = uncertified[i];
    s.notes = std::move(notes[i]);
    if (!problem.certify)
      s.notes.emplace_back("the problem has no certifier: paths not re-checked");
    result.planners.push_back(std::move(s));
  }

  if (!options.logPath.empty())
    writeFile(options.logPath, "benchmark log",
              [&](std::ostream& out) { return benchmark.saveResultsToStream(out); });
  if (!options.jsonPath.empty())
    writeFile(options.jsonPath, "benchmark JSON", [&](std::ostream& out) {
      out << toJson(result) << '\n';
      return static_cast<bool>(out);
    });
  return result;
}

std::string toJson(const BenchResult& result) {
  using json = nlohmann::ordered_json;
  const auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json planners = json::array();
  for (const PlannerSummary& s : result.planners) {
    json lengths = json::array();
    for (const auto& l : s.lengths) lengths.push_back(optional(l));
    planners.push_back({{"name", s.name},
                        {"runs", s.runs},
                        {"solved", s.solved},
                        {"uncertified", s.uncertified},
                        {"times", s.times},
                        {"lengths", lengths},
                        {"median_time", s.median_time},
                        {"median_path_length", optional(s.median_path_length)},
                        {"notes", s.notes}});
  }
  const json doc = {{"problem", result.problem},
                    {"time_limit", result.timeLimit},
                    {"seed", result.seed},
                    {"planners", planners}};
  return doc.dump(2);
}

std::string formatTable(const BenchResult& result) {
  std::ostringstream out;
  out << result.problem << ", " << result.timeLimit << " s per run, seed " << result.seed << '\n';
  out << std::left << std::setw(12) << "planner" << std::right << std::setw(6) << "runs"
      << std::setw(8) << "solved" << std::setw(17) << "median time [s]" << std::setw(15)
      << "median length" << '\n';
  for (const PlannerSummary& s : result.planners) {
    out << std::left << std::setw(12) << s.name << std::right << std::setw(6) << s.runs
        << std::setw(8) << s.solved << std::setw(17) << std::fixed << std::setprecision(3)
        << s.median_time << std::setw(15);
    if (s.median_path_length)
      out << *s.median_path_length;
    else
      out << "-";
    out << '\n';
  }
  for (const PlannerSummary& s : result.planners)
    for (const std::string& note : s.notes) out << "note: " << s.name << ' ' << note << '\n';
  return out.str();
}

}  // namespace qmp::bench
