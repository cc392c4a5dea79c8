#include "qmp/bench/benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <utility>

#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <nlohmann/json.hpp>

#include "bounded_run.h"
#include "qmp/error.h"
#include "qmp/problem/certifying_planner.h"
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
// Added by the post-run event; the types keep the log parseable.
const char* const kCertifiedKey = "certified BOOLEAN";
const char* const kResolutionKey = "certificate resolution REAL";
const char* const kFailureKey = "certificate failure TEXT";
const char* const kRetriesKey = "certify retries INTEGER";
const char* const kRestartsKey = "certify restarts INTEGER";
const char* const kCertifyTimeKey = "certification time REAL";
const char* const kSimplifiedCertifiedKey = "simplified certified BOOLEAN";
const char* const kSeedKey = "seed INTEGER";
const char* const kRunIndexKey = "run index INTEGER";
// Experiment properties: where the experiment stands in its campaign.
const char* const kProblemIndexKey = "problem index INTEGER";
const char* const kProblemsKey = "problems INTEGER";
const char* const kPlannersKey = "planners TEXT";
const char* const kPlannerIdsKey = "planner ids TEXT";
const char* const kCertifierKey = "certifier BOOLEAN";
const char* const kSimplifyKey = "simplify BOOLEAN";

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

using Properties = std::map<std::string, std::string>;

std::optional<double> readReal(const Properties& run, const char* key) {
  const auto it = run.find(key);
  if (it == run.end() || it->second.empty()) return std::nullopt;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return std::nullopt;  // "nan"/"inf" from a failed measurement
  }
}

std::optional<std::uint64_t> readInteger(const Properties& run, const char* key) {
  const auto it = run.find(key);
  if (it == run.end() || it->second.empty() ||
      it->second.find_first_not_of("0123456789") != std::string::npos || it->second.size() > 19)
    return std::nullopt;
  return std::stoull(it->second);
}

bool readBool(const Properties& run, const char* key) {
  const auto it = run.find(key);
  return it != run.end() && (it->second == "1" || it->second == "true");
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& item : items) s += (s.empty() ? "" : ",") + item;
  return s;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> items;
  std::istringstream in(s);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

void validate(const BenchOptions& options, std::size_t problems) {
  if (problems == 0) throw InputError("bench: no problems to benchmark");
  if (options.planners.empty()) throw InputError("bench: no planners to benchmark");
  if (options.runs == 0) throw InputError("bench: the number of runs must be at least 1");
  if (!(options.timeLimit > 0.0) || !std::isfinite(options.timeLimit))
    throw InputError("bench: the time limit must be a positive number of seconds");
  if (options.seed && *options.seed == 0)
    throw InputError("bench: the seed must be positive (OMPL ignores seed 0)");
  if (options.shardCount == 0 || options.shardIndex >= options.shardCount)
    throw InputError("bench: shard " + std::to_string(options.shardIndex) + "/" +
                     std::to_string(options.shardCount) +
                     " does not exist: K/N needs N >= 1 and 0 <= K < N");
  std::set<std::string> seen;
  for (const std::string& name : options.planners)
    if (!seen.insert(name).second)
      throw InputError("bench: planner '" + name + "' is listed twice");
  for (const auto& [name, params] : options.plannerParams)
    if (!seen.count(name))
      throw InputError("bench: parameters are given for planner '" + name +
                       "', which is not benchmarked");
}

/// Reseeds ompl::RNG: the RNGs created afterwards follow `seed`. OMPL
/// reports an error when RNGs exist already; here that is the intent.
void reseed(std::uint32_t seed) {
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(level);
}

/// SpaceInformation::setup() copies its state space's parameters, and those
/// of a projection ("projection.cellsize.0", ...) are getters bound to the
/// projection object. StateSpace::setup() registers new projections in place
/// of the old ones (RealVectorStateSpace draws a new random one each time), so
/// once a second SpaceInformation on the same space is set up (a certifier's,
/// a planner's), the first one's copies read freed projections, and
/// ompl::tools::Benchmark reads them: SimpleSetup::print before the run,
/// ParamSet::getParams before it. Copying the space's current parameters
/// again, as SpaceInformation::setup() does, binds them to the live projections.
void refreshParams(const ob::SpaceInformationPtr& si) {
  if (!si) return;
  ob::ParamSet& params = si->params();
  params.clear();
  params.include(si->getStateSpace()->params());
}

std::map<std::string, std::string> paramsOf(const BenchOptions& options, const std::string& name) {
  std::map<std::string, std::string> params;
  const auto it = options.plannerParams.find(name);
  if (it != options.plannerParams.end()) params = it->second;
  if (name == "qmp" || name == "qmpstar")
    for (const auto& [key, value] : options.qmpParams) params[key] = value;
  return params;
}

/// "; " separates a log's values and a line ends a run: neither may be in one.
std::string logSafe(std::string text) {
  for (char& c : text)
    if (c == ';' || c == '\n' || c == '\r') c = ',';
  return text;
}

/// The run properties of a CertifyingPlanner's last solve(): its retries
/// and, when it returned a path, whether one was certified. A simplified
/// path (Benchmark simplifies after solve(), at the planning resolution) is
/// certified too, by the run's end `end`; its length counts only if it
/// passes.
void recordCertification(const problem::Problem& problem,
                         std::chrono::steady_clock::time_point end, const ob::Planner& p,
                         Properties& run) {
  const auto* certifying = dynamic_cast<const problem::CertifyingPlanner*>(&p);
  if (certifying == nullptr) return;  // the problem has no certifier
  const problem::CertifyRecord& record = certifying->record();
  run[kRetriesKey] = std::to_string(record.retries);
  run[kRestartsKey] = std::to_string(record.restarts);
  run[kCertifyTimeKey] = std::to_string(record.certifySeconds);
  if (record.paths == 0) return;
  run[kCertifiedKey] = record.certified ? "1" : "0";
  run[kResolutionKey] = std::to_string(record.last.resolution);
  if (!record.certified) {
    run[kSolvedKey] = "0";
    run[kFailureKey] = logSafe(record.last.reason.empty() ? "rejected" : record.last.reason);
    return;
  }
  if (!readBool(run, kSolvedKey) || !run.count(kSimplifiedLengthKey)) return;
  const auto path = std::dynamic_pointer_cast<og::PathGeometric>(
      certifying->getProblemDefinition()->getSolutionPath());
  const problem::Certifier::Stop stop = [end] { return std::chrono::steady_clock::now() >= end; };
  run[kSimplifiedCertifiedKey] = path && problem.certify(*path, stop).valid ? "1" : "0";
}

/// One run as ompl::tools::Benchmark records it.
struct RunRecord {
  LogPlanner block;  ///< one run
  ot::Benchmark::CompleteExperiment exp;
};

/// The spaces whose motion checks end with a run: every level's and the
/// certificate's (a problem built from a file has one).
std::vector<ob::SpaceInformationPtr> checkedSpaces(const problem::Problem& problem) {
  std::vector<ob::SpaceInformationPtr> spaces = problem.levelSpaces();
  spaces.push_back(problem.certificateSi);
  return spaces;
}

RunRecord runOnce(const problem::Problem& problem, const std::string& plannerName,
                  std::uint32_t seed, const BenchOptions& options,
                  std::chrono::steady_clock::time_point deadline) {
  problem::PlannerOptions po;
  po.params = paramsOf(options, plannerName);
  po.seed = seed;
  po.certifyAndRetry = true;
  const ob::PlannerPtr planner = problem::makePlanner(plannerName, problem, po);

  og::SimpleSetup setup(problem.full());
  setup.setStartAndGoalStates(problem.startState(), problem.goalState());
  // The problem's certifier, or the planner's constructor, may have set up a
  // second SpaceInformation on a level's space. The planner's setup() inside
  // Benchmark leaves set-up spaces alone. (Setting the planner up here first
  // would break QRRT: Benchmark then hands it the problem definition again,
  // and OMPL's QRRT, once set up, keeps a pointer into the first one.)
  for (const auto& level : problem.levels) refreshParams(level.si);
  refreshParams(planner->getSpaceInformation());
  detail::BoundedBenchmark benchmark(setup, problem.name, checkedSpaces(problem));
  benchmark.setDeadline(deadline);
  benchmark.addPlanner(planner);
  benchmark.setPlannerSwitchEvent([&problem](const ob::PlannerPtr& p) {
    refreshParams(problem.full());
    refreshParams(p->getSpaceInformation());
  });
  // The planner certifies and retries inside its timed solve()
  // (certifying_planner.h); this records what it did.
  benchmark.setPostRunEvent([&problem, &benchmark](const ob::PlannerPtr& p,
                                                   ot::Benchmark::RunProperties& run) {
    recordCertification(problem, benchmark.runEnd(), *p, run);
  });

  // A planner that improves its path until the time is up leaves a share
  // of the limit to certification, as in `qmp plan`: inside the run when it
  // certifies there, else by a shorter run.
  double runTime = options.timeLimit;
  if (problem::runsToTimeLimit(*planner)) {
    if (auto* certifying = dynamic_cast<problem::CertifyingPlanner*>(planner.get()))
      certifying->setPlanningTime(problem::planningTime(options.timeLimit));
    else
      runTime = problem::planningTime(options.timeLimit);
  }
  ot::Benchmark::Request request(runTime, 4096.0, 1);
  request.displayProgress = false;    // it writes to std::cout
  request.saveConsoleOutput = false;  // it writes a file into the working directory
  request.simplify = options.simplify;
  benchmark.benchmark(request);

  RunRecord record;
  record.exp = benchmark.getRecordedExperimentData();
  if (record.exp.planners.empty() || record.exp.planners[0].runs.empty())
    throw std::runtime_error("bench: OMPL's benchmark recorded no run of " + plannerName + " on " +
                             problem.name);
  const ot::Benchmark::PlannerExperiment& pe = record.exp.planners[0];
  record.block.name = pe.name;
  record.block.common = pe.common;
  record.block.runs = {pe.runs[0]};
  if (!pe.runsProgressData.empty()) {
    record.block.hasProgress = true;
    record.block.progressNames = pe.progressPropertyNames;
    std::string line;
    for (const auto& point : pe.runsProgressData[0]) {
      for (const auto& [key, value] : point) line += value + ",";
      line += ";";
    }
    record.block.progress = {line};
  }
  return record;
}

std::string statusEnum() {
  std::string e = "status";
  for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
    e += "|" + ob::PlannerStatus(static_cast<ob::PlannerStatus::StatusType>(i)).asString();
  return e;
}

/// An experiment's header, before its runs.
LogExperiment header(const problem::Problem& problem, std::size_t index, std::size_t problems,
                     const std::vector<std::string>& plannerIds, unsigned baseSeed,
                     const BenchOptions& options) {
  LogExperiment exp;
  exp.version = OMPL_VERSION;
  exp.name = problem.name;
  exp.properties[kProblemIndexKey] = std::to_string(index);
  exp.properties[kProblemsKey] = std::to_string(problems);
  exp.properties[kPlannersKey] = join(options.planners);
  exp.properties[kPlannerIdsKey] = join(plannerIds);
  exp.properties[kCertifierKey] = problem.certify ? "1" : "0";
  exp.properties[kSimplifyKey] = options.simplify ? "1" : "0";
  exp.seed = baseSeed;
  exp.timeLimit = options.timeLimit;
  exp.memoryLimit = 4096.0;
  exp.runCount = options.runs;
  exp.enums = {statusEnum()};
  exp.startTime = ompl::time::as_string(ompl::time::now());
  return exp;
}

/// Adds a recorded run to its planner's block (appended in campaign order).
void addRun(LogExperiment& exp, RunRecord&& record, double seconds) {
  if (exp.setupInfo.empty()) {
    exp.setupInfo = record.exp.setupInfo;
    exp.cpuInfo = record.exp.cpuInfo;
    exp.host = record.exp.host;
    exp.startTime = ompl::time::as_string(record.exp.startTime);
  }
  exp.totalDuration += seconds;
  if (exp.planners.empty() || exp.planners.back().name != record.block.name) {
    exp.planners.push_back(std::move(record.block));
    return;
  }
  LogPlanner& p = exp.planners.back();
  p.runs.push_back(std::move(record.block.runs[0]));
  if (record.block.hasProgress) {
    p.hasProgress = true;
    p.progressNames = record.block.progressNames;
    p.progress.push_back(record.block.progress[0]);
  }
}

std::string plainName(const std::string& name, const std::vector<std::string>& ids,
                      const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < ids.size() && i < names.size(); ++i)
    if (ids[i] == name) return names[i];
  return name;
}

void writeFile(const std::string& path, const std::string& what,
               const std::function<bool(std::ostream&)>& write) {
  std::ofstream out(path);
  if (!out || !write(out) || !out.flush())
    throw InputError("cannot write " + what + " '" + path + "'");
}

/// The machine's CPU for the logs. OMPL runs `lscpu` for it (20 to 150 ms
/// under load, the time of a short run); on Linux the number of processors
/// and what /proc/cpuinfo says of the first are read instead.
std::string cpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  if (!in) return ompl::machine::getCPUInfo();
  static const char* const kKeys[] = {"vendor_id", "model name", "cpu family", "model",
                                      "stepping",  "cpu MHz",    "cache size", "flags"};
  std::ostringstream first;
  unsigned processors = 0;
  for (std::string line; std::getline(in, line);) {
    const std::string key = line.substr(0, line.find_first_of("\t:"));
    if (key == "processor") ++processors;
    if (processors == 1 && std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys))
      first << line << '\n';
  }
  return "CPU(s): " + std::to_string(processors) + "\n" + first.str();
}

/// `start` + `runs` x `limit` seconds; the far future past 1e9 s.
std::chrono::steady_clock::time_point scheduleEnd(std::chrono::steady_clock::time_point start,
                                                  unsigned runs, double limit) {
  const double seconds = runs * limit;
  if (!(seconds < 1e9)) return std::chrono::steady_clock::time_point::max();
  return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(seconds));
}

}  // namespace

std::uint32_t runSeed(unsigned baseSeed, const std::string& problem, const std::string& planner,
                      unsigned runIndex) {
  // FNV-1a over the four fields (NUL-separated), then SplitMix64's finalizer.
  std::uint64_t h = 14695981039346656037ull;
  const auto mix = [&h](const std::string& field) {
    for (const unsigned char c : field) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0u) * 1099511628211ull;
  };
  mix(std::to_string(baseSeed));
  mix(problem);
  mix(planner);
  mix(std::to_string(runIndex));
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return static_cast<std::uint32_t>(1 + h % 2147483646u);
}

std::vector<LogExperiment> runCampaign(const std::vector<BenchProblem>& problems,
                                       const BenchOptions& options) {
  const auto startedAt = options.startedAt.value_or(std::chrono::steady_clock::now());
  validate(options, problems.size());
  const auto limit = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options.timeLimit));
  const unsigned baseSeed =
      options.seed ? *options.seed : static_cast<unsigned>(1 + ompl::RNG::getSeed() % 2147483646u);

  // Every problem once, and every planner on it, so that a bad name, file or
  // parameter fails before any run.
  std::vector<LogExperiment> exps;
  std::set<std::string> names;
  for (std::size_t p = 0; p < problems.size(); ++p) {
    reseed(baseSeed);
    const problem::Problem problem = problems[p].load();
    if (!names.insert(problem.name).second)
      throw InputError("bench: two problems are named '" + problem.name + "' (" + problems[p].spec +
                       "); the runs' seeds need distinct names");
    std::vector<std::string> ids;
    for (const std::string& name : options.planners) {
      problem::PlannerOptions po;
      po.params = paramsOf(options, name);
      ids.push_back("geometric_" + problem::makePlanner(name, problem, po)->getName());
    }
    exps.push_back(header(problem, p, problems.size(), ids, baseSeed, options));
  }

  const std::size_t planners = options.planners.size(), runs = options.runs;
  const std::size_t triples = problems.size() * planners * runs;
  unsigned total = 0, done = 0;
  for (std::size_t i = options.shardIndex; i < triples; i += options.shardCount) ++total;
  for (std::size_t i = options.shardIndex; i < triples; i += options.shardCount) {
    const std::size_t p = i / (planners * runs), l = (i / runs) % planners;
    const auto r = static_cast<unsigned>(i % runs);
    const std::string& plannerName = options.planners[l];
    const std::uint32_t seed = runSeed(baseSeed, exps[p].name, plannerName, r);
    const auto start = std::chrono::steady_clock::now();
    // The run's limit covers its problem copy, planner, path properties and
    // certificate, and the runs keep to the schedule from the start.
    const std::chrono::steady_clock::time_point deadline =
        std::min(start + limit, scheduleEnd(startedAt, done + 1, options.timeLimit));
    reseed(seed);
    const problem::Problem problem = problems[p].load();
    RunRecord record = runOnce(problem, plannerName, seed, options, deadline);
    Properties& run = record.block.runs[0];
    run[kSeedKey] = std::to_string(seed);
    run[kRunIndexKey] = std::to_string(r);
    const bool solved = readBool(run, kSolvedKey);
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    addRun(exps[p], std::move(record), seconds.count());
    ++done;
    if (!options.quiet && options.progress) {
      BenchProgress progress;
      progress.problem = exps[p].name;
      progress.planner = plannerName;
      progress.run = r;
      progress.runs = options.runs;
      progress.plannerIndex = static_cast<unsigned>(l);
      progress.planners = static_cast<unsigned>(planners);
      progress.done = done;
      progress.total = total;
      progress.solved = solved;
      options.progress(progress);
    }
  }
  const std::string cpu = cpuInfo();
  for (LogExperiment& exp : exps) exp.cpuInfo = cpu;
  return exps;
}

BenchResult runBenchmark(const problem::Problem& problem, const BenchOptions& options) {
  const std::vector<BenchProblem> problems = {{problem.name, [&problem] { return problem; }}};
  const std::vector<LogExperiment> exps = runCampaign(problems, options);
  const BenchResult result = summarize(exps.at(0));
  if (!options.logPath.empty())
    writeFile(options.logPath, "benchmark log",
              [&](std::ostream& out) { return writeLog(out, exps[0]); });
  if (!options.jsonPath.empty())
    writeFile(options.jsonPath, "benchmark JSON", [&](std::ostream& out) {
      out << toJson(result) << '\n';
      return static_cast<bool>(out);
    });
  return result;
}

BenchResult summarize(const LogExperiment& exp) {
  BenchResult result;
  result.problem = exp.name;
  result.timeLimit = exp.timeLimit;
  result.seed = static_cast<unsigned>(exp.seed);
  const auto property = [&exp](const char* key) {
    const auto it = exp.properties.find(key);
    return it == exp.properties.end() ? std::string() : it->second;
  };
  const bool simplify = property(kSimplifyKey) == "1";
  const bool certifier = property(kCertifierKey) != "0";
  const std::vector<std::string> names = split(property(kPlannersKey));
  const std::vector<std::string> ids = split(property(kPlannerIdsKey));
  for (const LogPlanner& block : exp.planners) {
    PlannerSummary s;
    s.name = plainName(block.name, ids, names);
    std::vector<double> solvedLengths;
    for (std::size_t k = 0; k < block.runs.size(); ++k) {
      const Properties& run = block.runs[k];
      ++s.runs;
      const bool solved = readBool(run, kSolvedKey);
      const auto index = readInteger(run, kRunIndexKey);
      s.runIndices.push_back(index ? static_cast<unsigned>(*index) : static_cast<unsigned>(k));
      s.seeds.push_back(readInteger(run, kSeedKey).value_or(0));
      s.solvedFlags.push_back(solved);
      double time = readReal(run, kTimeKey).value_or(exp.timeLimit);
      std::optional<double> length;
      const auto retries = readInteger(run, kRetriesKey);
      s.retries.push_back(retries ? static_cast<unsigned>(*retries) : 0u);
      s.certifyRetries += s.retries.back();
      if (const auto restarts = readInteger(run, kRestartsKey))
        s.certifyRestarts += static_cast<unsigned>(*restarts);
      if (solved) {
        ++s.solved;
        const auto simplifiedCertified = run.find(kSimplifiedCertifiedKey);
        if (simplify && (simplifiedCertified == run.end() || readBool(run, kSimplifiedCertifiedKey)))
          length = readReal(run, kSimplifiedLengthKey);
        if (!length) length = readReal(run, kLengthKey);
        if (length) solvedLengths.push_back(*length);
      } else {
        time = exp.timeLimit;
      }
      if (run.count(kCertifiedKey) && !readBool(run, kCertifiedKey)) {
        ++s.uncertified;
        const auto failure = run.find(kFailureKey);
        const unsigned retries = s.retries.back();
        s.notes.push_back("run " + std::to_string(s.runIndices.back()) +
                          ": no certified path within the time limit after " +
                          std::to_string(retries) + (retries == 1 ? " retry" : " retries") +
                          (failure == run.end() ? "" : " (last failure: " + failure->second + ")"));
      }
      s.times.push_back(time);
      s.lengths.push_back(length);
    }
    s.median_time = median(s.times);
    if (!solvedLengths.empty()) s.median_path_length = median(solvedLengths);
    if (!certifier) s.notes.emplace_back("the problem has no certifier: paths not re-checked");
    result.planners.push_back(std::move(s));
  }
  return result;
}

namespace {

nlohmann::ordered_json toJsonValue(const BenchResult& result) {
  using json = nlohmann::ordered_json;
  const auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json planners = json::array();
  for (const PlannerSummary& s : result.planners) {
    json lengths = json::array();
    for (const auto& l : s.lengths) lengths.push_back(optional(l));
    json flags = json::array();
    for (const bool f : s.solvedFlags) flags.push_back(f);
    planners.push_back({{"name", s.name},
                        {"runs", s.runs},
                        {"solved", s.solved},
                        {"uncertified", s.uncertified},
                        {"certify_retries", s.certifyRetries},
                        {"certify_restarts", s.certifyRestarts},
                        {"retries", s.retries},
                        {"times", s.times},
                        {"lengths", lengths},
                        {"run_indices", s.runIndices},
                        {"seeds", s.seeds},
                        {"solved_flags", flags},
                        {"median_time", s.median_time},
                        {"median_path_length", optional(s.median_path_length)},
                        {"notes", s.notes}});
  }
  return {{"problem", result.problem},
          {"time_limit", result.timeLimit},
          {"seed", result.seed},
          {"planners", planners}};
}

}  // namespace

std::string toJson(const BenchResult& result) { return toJsonValue(result).dump(2); }

std::string toJson(const std::vector<BenchResult>& results,
                   std::optional<std::pair<unsigned, unsigned>> shard) {
  using json = nlohmann::ordered_json;
  json doc;
  if (results.size() == 1) {
    doc = toJsonValue(results[0]);
  } else {
    json problems = json::array();
    for (const BenchResult& r : results) problems.push_back(toJsonValue(r));
    doc = {{"problems", problems}};
  }
  if (shard) doc["shard"] = {{"index", shard->first}, {"count", shard->second}};
  return doc.dump(2);
}

std::string formatTable(const BenchResult& result) {
  std::ostringstream out;
  out << result.problem << ", " << result.timeLimit << " s per run, seed " << result.seed << '\n';
  out << std::left << std::setw(12) << "planner" << std::right << std::setw(6) << "runs"
      << std::setw(8) << "solved" << std::setw(17) << "median time [s]" << std::setw(15)
      << "median length" << std::setw(13) << "uncertified" << std::setw(9) << "retries" << '\n';
  for (const PlannerSummary& s : result.planners) {
    out << std::left << std::setw(12) << s.name << std::right << std::setw(6) << s.runs
        << std::setw(8) << s.solved << std::setw(17) << std::fixed << std::setprecision(3)
        << s.median_time << std::setw(15);
    if (s.median_path_length)
      out << *s.median_path_length;
    else
      out << "-";
    out << std::setw(13) << s.uncertified << std::setw(9) << s.certifyRetries << '\n';
  }
  for (const PlannerSummary& s : result.planners)
    for (const std::string& note : s.notes) out << "note: " << s.name << ' ' << note << '\n';
  return out.str();
}

}  // namespace qmp::bench
