#include "bounded_run.h"

#include <algorithm>
#include <condition_variable>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>
#include <ompl/util/Time.h>

#include "qmp/planners/qmp.h"
#include "qmp/problem/planner_factory.h"
#include "qmp/spaces/motion_stop.h"

namespace qmp::bench::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace om = ompl::machine;
using Clock = BoundedBenchmark::Clock;

namespace {

std::string real(double x) { return ompl::toString(x); }

/// OMPL's console output off while the benchmark runs, as OMPL's
/// benchmark does without a console file; restored on the way out.
class QuietOmpl {
 public:
  QuietOmpl() : saved_(ompl::msg::getOutputHandler()) { ompl::msg::noOutputHandler(); }
  ~QuietOmpl() { ompl::msg::useOutputHandler(saved_); }
  QuietOmpl(const QuietOmpl&) = delete;
  QuietOmpl& operator=(const QuietOmpl&) = delete;

 private:
  ompl::msg::OutputHandler* saved_;
};

/// Reads the planner's progress properties every `period` seconds while it
/// solves (the first after one period), until destroyed.
class ProgressSampler {
 public:
  ProgressSampler(const ob::Planner::PlannerProgressProperties& properties, double period)
      : properties_(properties),
        period_(
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period))) {
    if (!properties_.empty()) thread_ = std::thread([this] { loop(); });
  }
  ~ProgressSampler() { stop(); }
  ProgressSampler(const ProgressSampler&) = delete;
  ProgressSampler& operator=(const ProgressSampler&) = delete;

  /// Stops sampling and hands over the samples.
  ompl::tools::Benchmark::RunProgressData take() {
    stop();
    return std::move(data_);
  }

 private:
  void stop() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  void loop() {
    const auto started = Clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, period_, [this] { return done_; })) {
      std::map<std::string, std::string> sample;
      sample["time REAL"] = real(std::chrono::duration<double>(Clock::now() - started).count());
      for (const auto& [name, read] : properties_) sample[name] = read();
      data_.push_back(std::move(sample));
    }
  }

  const ob::Planner::PlannerProgressProperties& properties_;
  const Clock::duration period_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_{false};
  ompl::tools::Benchmark::RunProgressData data_;
  std::thread thread_;
};

/// Vertices and edges as PlannerData would count them, where the planner
/// can tell without a copy: QMP (the sum over its levels) and those of
/// problem::graphSize.
std::optional<std::pair<std::size_t, std::size_t>> knownGraphSize(const ob::PlannerPtr& planner) {
  if (const auto qmp = std::dynamic_pointer_cast<planners::QMP>(planner)) {
    std::size_t vertices = 0, edges = 0;
    for (const planners::LevelStats& level : qmp->levelStats()) {
      vertices += level.vertices;
      edges += level.edges;
    }
    return std::make_pair(vertices, edges);
  }
  return problem::graphSize(planner);
}

/// Reports an error of a run's step on stderr and to OMPL's log, as OMPL's
/// benchmark does, and goes on.
template <class F>
void guarded(const std::string& what, F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    std::ostringstream msg;
    msg << "There was an error " << what << ": " << e.what();
    std::cerr << msg.str() << std::endl;
    OMPL_ERROR("%s", msg.str().c_str());
  }
}

}  // namespace

BoundedBenchmark::BoundedBenchmark(og::SimpleSetup& setup, const std::string& name,
                                   std::vector<ob::SpaceInformationPtr> checked)
    : ompl::tools::Benchmark(setup, name), checked_(std::move(checked)) {}

void BoundedBenchmark::benchmark(const Request& req) {
  if (gsetup_ == nullptr) throw std::logic_error("BoundedBenchmark: geometric setups only");
  if (!gsetup_->getSpaceInformation()->isSetup()) gsetup_->getSpaceInformation()->setup();
  if (!gsetup_->getGoal() || planners_.empty()) {
    OMPL_ERROR("BoundedBenchmark: no goal or no planner");
    return;
  }
  configure(req);
  const QuietOmpl quiet;
  memStart_ = om::getProcessMemoryUsage();
  for (std::size_t i = 0; i < planners_.size(); ++i) runPlanner(i, req);
  status_.running = false;
  status_.progressPercentage = 100.0;
  exp_.totalDuration = ompl::time::seconds(ompl::time::now() - exp_.startTime);
}

void BoundedBenchmark::configure(const Request& req) {
  status_.running = true;
  exp_.totalDuration = 0.0;
  exp_.maxTime = req.maxTime;
  exp_.maxMem = req.maxMem;
  exp_.runCount = req.runCount;
  exp_.host = om::getHostname();
  exp_.seed = ompl::RNG::getSeed();
  exp_.startTime = ompl::time::now();
  exp_.planners.clear();
  exp_.planners.resize(planners_.size());
  const ob::ProblemDefinitionPtr& pdef = gsetup_->getProblemDefinition();
  for (std::size_t i = 0; i < planners_.size(); ++i) {
    planners_[i]->setProblemDefinition(pdef);
    if (!planners_[i]->isSetup()) planners_[i]->setup();
    exp_.planners[i].name = "geometric_" + planners_[i]->getName();
  }
  exp_.setupInfo = setupInfo();
}

std::string BoundedBenchmark::setupInfo() const {
  // SimpleSetup::print would also measure the space by sampling: 1000
  // states and 1000 motions (seconds with huge bounds), and sampling rates;
  // those lines are left out.
  const ob::SpaceInformationPtr& si = gsetup_->getSpaceInformation();
  std::stringstream info;
  const ob::StateSpacePtr& space = si->getStateSpace();
  info << "Properties of the state space '" << space->getName() << "'" << std::endl
       << "  - dimension: " << space->getDimension() << std::endl
       << "  - extent: " << space->getMaximumExtent() << std::endl
       << "  - (not measured: the probability of valid states, the average length of a "
          "valid motion, the sampling rates)"
       << std::endl;
  si->printSettings(info);
  gsetup_->getProblemDefinition()->print(info);
  info << std::endl << "Properties of benchmarked planners:" << std::endl;
  for (const auto& planner : planners_) planner->printProperties(info);
  return info.str();
}

void BoundedBenchmark::runPlanner(std::size_t index, const Request& req) {
  const ob::PlannerPtr& planner = planners_[index];
  PlannerExperiment& record = exp_.planners[index];
  status_.activePlanner = record.name;
  guarded("in the planner-switch event", [&] {
    if (plannerSwitch_) plannerSwitch_(planner);
  });
  gsetup_->setup();
  planner->params().getParams(record.common);
  planner->getSpaceInformation()->params().getParams(record.common);
  record.progressPropertyNames = {"time REAL"};
  for (const auto& property : planner->getPlannerProgressProperties())
    record.progressPropertyNames.push_back(property.first);
  std::sort(record.progressPropertyNames.begin(), record.progressPropertyNames.end());
  for (unsigned run = 0; run < std::max(1u, req.runCount); ++run) {
    status_.activeRun = run;
    status_.progressPercentage =
        100.0 * (req.runCount * index + run) / (planners_.size() * std::max(1u, req.runCount));
    runOnce(index, req);
  }
}

void BoundedBenchmark::runOnce(std::size_t index, const Request& req) {
  const ob::PlannerPtr& planner = planners_[index];
  guarded("while preparing for a run", [&] {
    planner->clear();
    gsetup_->getProblemDefinition()->clearSolutionPaths();
    gsetup_->getSpaceInformation()->getMotionValidator()->resetMotionCounter();
  });
  guarded("in the pre-run event", [&] {
    if (preRun_) preRun_(planner);
  });
  const auto limit =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(req.maxTime));
  runEnd_ = std::min(Clock::now() + limit, deadline_);
  // Every motion check of the run (planner, path properties, simplifier,
  // certification) ends at its end.
  const spaces::StopScope stop(checked_, [end = runEnd_] { return Clock::now() >= end; });
  const auto maxMem = static_cast<om::MemUsage_t>(memStart_ + req.maxMem * 1024.0 * 1024.0);
  const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
      ob::PlannerTerminationCondition([end = runEnd_] { return Clock::now() >= end; }),
      ob::PlannerTerminationCondition([maxMem] { return om::getProcessMemoryUsage() > maxMem; },
                                      0.1));
  ob::PlannerStatus status;
  const ompl::time::point started = ompl::time::now();
  RunProgressData progress;
  guarded("executing the planner", [&] {
    ProgressSampler sampler(planner->getPlannerProgressProperties(), req.timeBetweenUpdates);
    status = planner->solve(ptc);
    progress = sampler.take();
  });
  const double used = ompl::time::seconds(ompl::time::now() - started);
  const om::MemUsage_t memory = om::getProcessMemoryUsage();

  RunProperties run;
  run["time REAL"] = real(used);
  run["memory REAL"] = real(memory > memStart_ ? (memory - memStart_) / (1024.0 * 1024.0) : 0.0);
  run["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::StatusType(status)));
  run["solved BOOLEAN"] = std::to_string(gsetup_->haveExactSolutionPath());
  run["valid segment fraction REAL"] =
      real(gsetup_->getSpaceInformation()->getMotionValidator()->getValidMotionFraction());
  guarded("in the extraction of the run's results", [&] {
    if (gsetup_->haveSolutionPath()) pathProperties(run, req.simplify);
    graphProperties(run, planner);
  });
  guarded("in the post-run event", [&] {
    if (postRun_) postRun_(planner, run);
  });
  exp_.planners[index].runs.push_back(std::move(run));
  if (!planner->getPlannerProgressProperties().empty())
    exp_.planners[index].runsProgressData.push_back(std::move(progress));
}

void BoundedBenchmark::pathProperties(RunProperties& run, bool simplify) const {
  const ob::ProblemDefinitionPtr& pdef = gsetup_->getProblemDefinition();
  run["approximate solution BOOLEAN"] = std::to_string(pdef->hasApproximateSolution());
  run["solution difference REAL"] = real(pdef->getSolutionDifference());
  describePath(run, "solution ", "correct solution");
  if (!simplify || !timeLeft()) return;
  const ompl::time::point started = ompl::time::now();
  gsetup_->simplifySolution(
      ob::PlannerTerminationCondition([end = runEnd_] { return Clock::now() >= end; }));
  run["simplification time REAL"] = real(ompl::time::seconds(ompl::time::now() - started));
  describePath(run, "simplified solution ", "simplified correct solution");
}

void BoundedBenchmark::describePath(RunProperties& run, const std::string& prefix,
                                    const std::string& correct) const {
  og::PathGeometric& path = gsetup_->getSolutionPath();
  run[prefix + "length REAL"] = real(path.length());
  run[prefix + "smoothness REAL"] = real(path.smoothness());
  run[prefix + "clearance REAL"] = real(path.clearance());
  run[prefix + "segments INTEGER"] = std::to_string(path.getStateCount() - 1);
  // The checks end with the run; one that the end cut short proves nothing
  // and is left out (the log then has no value for it).
  const ob::StateSpacePtr& space = gsetup_->getStateSpace();
  const unsigned factor = space->getValidSegmentCountFactor();
  for (const bool strict : {false, true}) {
    if (!timeLeft()) return;
    space->setValidSegmentCountFactor(strict ? 4 * factor : factor);
    const bool valid = path.check();
    space->setValidSegmentCountFactor(factor);
    if (valid || timeLeft())
      run[correct + (strict ? " strict" : "") + " BOOLEAN"] = std::to_string(valid);
  }
}

void BoundedBenchmark::graphProperties(RunProperties& run, const ob::PlannerPtr& planner) const {
  if (const auto size = knownGraphSize(planner)) {
    run["graph states INTEGER"] = std::to_string(size->first);
    run["graph motions INTEGER"] = std::to_string(size->second);
    // What Planner::getPlannerData adds as the PlannerData's properties.
    for (const auto& [name, read] : planner->getPlannerProgressProperties()) run[name] = read();
    return;
  }
  ob::PlannerData data(gsetup_->getSpaceInformation());
  planner->getPlannerData(data);
  run["graph states INTEGER"] = std::to_string(data.numVertices());
  run["graph motions INTEGER"] = std::to_string(data.numEdges());
  for (const auto& [name, value] : data.properties) run[name] = value;
}

}  // namespace qmp::bench::detail
