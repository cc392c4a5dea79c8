// BoundedBenchmark: the same record as OMPL's benchmark when a run has
// time, and no long motion check once its deadline has passed.
#include "../../src/bench/bounded_run.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "qmp/collision/motion_validator.h"
#include "qmp/spaces/motion_stop.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;
using qmp::bench::detail::BoundedBenchmark;

/// A free line whose checker counts its calls; motions end to end have
/// 500,000 states at the validator's resolution.
struct Line {
  std::shared_ptr<std::atomic<std::size_t>> checks = std::make_shared<std::atomic<std::size_t>>(0);
  ob::SpaceInformationPtr si;

  explicit Line(double length) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(1);
    space->setBounds(0.0, length);
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([c = checks](const ob::State*) {
      c->fetch_add(1);
      return true;
    });
    auto bound = [s = si->getStateSpace()](const ob::State* a, const ob::State* b) {
      return s->distance(a, b);
    };
    si->setMotionValidator(
        std::make_shared<qmp::collision::DisplacementMotionValidator>(si, bound, length / 500'000));
    si->setup();
  }
  void query(og::SimpleSetup& setup, double from, double to) const {
    ob::ScopedState<> start(si), goal(si);
    start[0] = from;
    goal[0] = to;
    setup.setStartAndGoalStates(start, goal);
  }
};

/// Reports the straight motion from start to goal as its exact solution,
/// unchecked, whatever its termination condition says.
class StraightPlanner : public ob::Planner {
 public:
  explicit StraightPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Straight") {}
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
    auto path = std::make_shared<og::PathGeometric>(
        si_, pdef_->getStartState(0), pdef_->getGoal()->as<ob::GoalState>()->getState());
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
};

std::set<std::string> keys(const std::map<std::string, std::string>& properties) {
  std::set<std::string> out;
  for (const auto& [key, value] : properties) out.insert(key);
  return out;
}

TEST(BoundedBenchmark, RecordsWhatOmplsBenchmarkRecordsWhenTheRunHasTime) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const Line line(10.0);
  ot::Benchmark::Request request(10.0, 4096.0, 1);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = true;

  og::SimpleSetup ours(line.si), theirs(line.si);
  line.query(ours, 1.0, 9.0);
  line.query(theirs, 1.0, 9.0);
  BoundedBenchmark bounded(ours, "line", {line.si});
  bounded.addPlanner(std::make_shared<og::RRTConnect>(line.si));
  bounded.benchmark(request);
  ot::Benchmark omplBenchmark(theirs, "line");
  omplBenchmark.addPlanner(std::make_shared<og::RRTConnect>(line.si));
  omplBenchmark.benchmark(request);

  const auto& a = bounded.getRecordedExperimentData();
  const auto& b = omplBenchmark.getRecordedExperimentData();
  ASSERT_EQ(a.planners.size(), 1u);
  ASSERT_EQ(b.planners.size(), 1u);
  EXPECT_EQ(a.planners[0].name, b.planners[0].name);
  ASSERT_EQ(a.planners[0].runs.size(), 1u);
  EXPECT_EQ(keys(a.planners[0].runs[0]), keys(b.planners[0].runs[0]));
  EXPECT_EQ(a.planners[0].runs[0].at("solved BOOLEAN"), "1");
  EXPECT_EQ(a.planners[0].runs[0].at("correct solution BOOLEAN"), "1");
  EXPECT_EQ(a.planners[0].runs[0].at("simplified correct solution strict BOOLEAN"), "1");
  EXPECT_EQ(keys(a.planners[0].common), keys(b.planners[0].common));
  EXPECT_EQ(a.planners[0].progressPropertyNames, b.planners[0].progressPropertyNames);
  EXPECT_EQ(a.planners[0].runsProgressData.size(), b.planners[0].runsProgressData.size());
  EXPECT_EQ(a.maxTime, b.maxTime);
  EXPECT_EQ(a.runCount, b.runCount);
  EXPECT_EQ(a.host, b.host);
  EXPECT_FALSE(a.setupInfo.empty());
}

TEST(BoundedBenchmark, APathPastTheDeadlineIsNotCheckedAndItsChecksAreLeftOut) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const Line line(5e4);
  og::SimpleSetup setup(line.si);
  line.query(setup, 0.0, 5e4);  // one motion of 500,000 states
  ot::Benchmark::Request request(10.0, 4096.0, 1);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = true;
  BoundedBenchmark bounded(setup, "line", {line.si});
  bounded.setDeadline(BoundedBenchmark::Clock::now());  // already past
  bounded.addPlanner(std::make_shared<StraightPlanner>(line.si));
  const std::size_t before = line.checks->load();
  bounded.benchmark(request);

  const auto& run = bounded.getRecordedExperimentData().planners.at(0).runs.at(0);
  EXPECT_EQ(run.at("solved BOOLEAN"), "1");
  EXPECT_EQ(run.at("solution segments INTEGER"), "1");
  // Checking the path would take a million calls (twice 500,000).
  EXPECT_LT(line.checks->load() - before, qmp::spaces::MotionStop::kPollInterval);
  EXPECT_EQ(run.count("correct solution BOOLEAN"), 0u);
  EXPECT_EQ(run.count("correct solution strict BOOLEAN"), 0u);
  EXPECT_EQ(run.count("simplification time REAL"), 0u);
  EXPECT_EQ(qmp::spaces::motionStopOf(*line.si)->armed(), 0u);
}

TEST(BoundedBenchmark, WithTimeLeftTheSamePathIsCheckedToTheEnd) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const Line line(5e4);
  og::SimpleSetup setup(line.si);
  line.query(setup, 0.0, 5e4);
  ot::Benchmark::Request request(600.0, 4096.0, 1);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = false;
  BoundedBenchmark bounded(setup, "line", {line.si});
  bounded.addPlanner(std::make_shared<StraightPlanner>(line.si));
  const std::size_t before = line.checks->load();
  bounded.benchmark(request);
  const auto& run = bounded.getRecordedExperimentData().planners.at(0).runs.at(0);
  EXPECT_EQ(run.at("correct solution BOOLEAN"), "1");
  EXPECT_EQ(run.at("correct solution strict BOOLEAN"), "1");
  EXPECT_GE(line.checks->load() - before, 2 * 500'000u);
}

}  // namespace
