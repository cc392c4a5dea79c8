#include "qmp/problem/planner_factory.h"

#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "../ompl_leaks.h"
#include "qmp/error.h"
#include "qmp/planners/qmp.h"
#include "qmp/problem/builtin.h"

namespace qp = qmp::problem;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const qmp::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

/// Solves `problem` with `planner` on the full level, as the CLI does.
bool solves(const qp::Problem& problem, const ob::PlannerPtr& planner, double seconds) {
  og::SimpleSetup setup(problem.full());
  setup.setStartAndGoalStates(problem.startState(), problem.goalState());
  setup.setPlanner(planner);
  return setup.solve(seconds) == ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace

TEST(PlannerFactory, NamesTheTenPlannersQmpFirstAndTheOptimizingOnesLast) {
  const std::vector<std::string> expected{"qmp",    "prm",  "lazyprm", "rrtconnect", "est",
                                          "kpiece", "qrrt", "qmpstar", "prmstar",    "rrtstar"};
  EXPECT_EQ(qp::plannerNames(), expected);
}

TEST(PlannerFactory, TheOptimizingPlannersAreTheOnesThatRunToTheTimeLimit) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  for (const std::string& name : qp::plannerNames()) {
    const ob::PlannerPtr planner = qp::makePlanner(name, problem);
    const bool optimizing = name == "qmpstar" || name == "prmstar" || name == "rrtstar";
    EXPECT_EQ(qp::runsToTimeLimit(*planner), optimizing) << name;
    if (optimizing) {
      EXPECT_TRUE(planner->getSpecs().optimizingPaths) << name;
    }
  }
  const ob::PlannerPtr star = qp::makePlanner("qmpstar", problem);
  EXPECT_EQ(star->getName(), "QMPstar");
  ASSERT_TRUE(std::dynamic_pointer_cast<qmp::planners::QMPstar>(star));
  // QMP* takes QMP's parameters, the problem's epsilon included.
  EXPECT_DOUBLE_EQ(star->as<qmp::planners::QMP>()->settings().epsilon, problem.epsilon);
  qp::PlannerOptions paper;
  paper.params = {{"mode", "paper"}};
  const ob::PlannerPtr paperStar = qp::makePlanner("qmpstar", problem, paper);
  EXPECT_TRUE(paperStar->as<qmp::planners::QMP>()->settings().isPaper());
}

TEST(PlannerFactory, MakesEveryOmplPlannerOnTheFullLevelsSpaceInformation) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  for (const std::string name : {"prm", "lazyprm", "rrtconnect", "est", "kpiece", "qrrt"}) {
    const ob::PlannerPtr planner = qp::makePlanner(name, problem);
    ASSERT_TRUE(planner) << name;
    EXPECT_EQ(planner->getSpaceInformation().get(), problem.full().get()) << name;
  }
}

TEST(PlannerFactory, AnOptimizingPlannerLeavesATenthOfTheLimitButAtLeastHalfASecond) {
  EXPECT_DOUBLE_EQ(qp::planningTime(20.0), 18.0);
  EXPECT_DOUBLE_EQ(qp::planningTime(5.0), 4.5);
  EXPECT_DOUBLE_EQ(qp::planningTime(2.0), 1.5);
  EXPECT_DOUBLE_EQ(qp::planningTime(1.0), 0.5);  // at most half the limit
  EXPECT_DOUBLE_EQ(qp::planningTime(0.2), 0.1);
}

TEST(PlannerFactory, RejectsAnUnknownPlannerListingTheKnownOnes) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  const std::string msg = messageOf([&] { qp::makePlanner("rrtsharp", problem); });
  EXPECT_NE(msg.find("'rrtsharp'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rrtconnect"), std::string::npos) << msg;
}

TEST(PlannerFactory, AppliesAParameterOverrideThroughTheParamSet) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  qp::PlannerOptions options;
  options.params = {{"range", "0.125"}};
  const ob::PlannerPtr planner = qp::makePlanner("rrtconnect", problem, options);
  EXPECT_DOUBLE_EQ(planner->as<og::RRTConnect>()->getRange(), 0.125);
}

TEST(PlannerFactory, RejectsAnUnknownParameterListingTheKnownOnes) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  qp::PlannerOptions options;
  options.params = {{"rnage", "0.1"}};
  const std::string msg = messageOf([&] { qp::makePlanner("rrtconnect", problem, options); });
  EXPECT_NE(msg.find("'rnage'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("range"), std::string::npos) << msg;
}

TEST(PlannerFactory, RejectsAParameterValueThatDoesNotParse) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  qp::PlannerOptions options;
  options.params = {{"range", "far"}};
  const std::string msg = messageOf([&] { qp::makePlanner("rrtconnect", problem, options); });
  EXPECT_NE(msg.find("'far'"), std::string::npos) << msg;
}

TEST(PlannerFactory, RegistersAProjectionOnACompoundOfSO2Spaces) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (int i = 0; i < 4; ++i) space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  space->setup();
  ASSERT_FALSE(space->hasDefaultProjection());
  qp::ensureDefaultProjection(space);
  ASSERT_TRUE(space->hasDefaultProjection());
  EXPECT_EQ(space->getDefaultProjection()->getDimension(), 3u);
}

TEST(PlannerFactory, KpieceSolvesAFreeCompoundOfSO2Spaces) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (int i = 0; i < 3; ++i) space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  qp::Problem problem;
  problem.name = "free SO2^3";
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  qp::Level level;
  level.name = "SO2^3";
  level.si = si;
  problem.levels.push_back(level);
  problem.start = {0.0, 0.0, 0.0};
  problem.goal = {2.0, -2.0, 3.0};
  const ob::PlannerPtr planner = qp::makePlanner("kpiece", problem);
  EXPECT_TRUE(solves(problem, planner, 5.0));
}

TEST(PlannerFactory, QrrtSolvesHypercube4OnTheLevels) {
  // OMPL 1.5's QRRTImpl::grow and QuotientSpaceGraph::init leak their
  // configurations (ompl#1309); what the factory's subclass can plug it does.
  const qmp::test::OmplLeaksIgnored omplLeaks("qrrt");
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  EXPECT_TRUE(solves(problem, qp::makePlanner("qrrt", problem), 20.0));
}

TEST(PlannerFactory, GivesQmpTheProblemsLevelsAndEpsilon) {
  qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  problem.epsilon = 0.02;
  const ob::PlannerPtr planner = qp::makePlanner("qmp", problem);
  const auto* qmp = planner->as<qmp::planners::QMP>();
  EXPECT_EQ(qmp->levelCount(), problem.levels.size());
  EXPECT_DOUBLE_EQ(qmp->settings().epsilon, 0.02);
  EXPECT_EQ(planner->getSpaceInformation().get(), problem.full().get());
}

TEST(PlannerFactory, LetsAQmpParameterOverrideTheProblemsEpsilon) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  qp::PlannerOptions options;
  options.params = {{"epsilon", "0.25"}, {"nearest_neighbors", "7"}};
  const ob::PlannerPtr planner = qp::makePlanner("qmp", problem, options);
  EXPECT_DOUBLE_EQ(planner->as<qmp::planners::QMP>()->settings().epsilon, 0.25);
  EXPECT_EQ(planner->as<qmp::planners::QMP>()->settings().nearestNeighbors, 7u);
}

TEST(PlannerFactory, RejectsABadQmpParameterValueAsInputError) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  qp::PlannerOptions options;
  options.params = {{"metric", "manhattan"}};
  const std::string msg = messageOf([&] { qp::makePlanner("qmp", problem, options); });
  EXPECT_NE(msg.find("'metric'"), std::string::npos) << msg;
}

TEST(PlannerFactory, QmpSolvesHypercube6WithASeed) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-6");
  qp::PlannerOptions options;
  options.seed = 3;
  EXPECT_TRUE(solves(problem, qp::makePlanner("qmp", problem, options), 20.0));
}

TEST(PlannerFactory, GraphSizeCountsTheEdgesThatPlannerDataHoldsWithoutACopy) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  for (const std::string name : {"prm", "lazyprm", "rrtconnect"}) {
    for (const double seconds : {0.05, 1.0}) {  // cut short, and (likely) solved
      const qmp::test::OmplLeaksIgnored omplLeaks(name);
      const ob::PlannerPtr planner = qp::makePlanner(name, problem);
      solves(problem, planner, seconds);
      const auto size = qp::graphSize(planner);
      ASSERT_TRUE(size) << name;
      ob::PlannerData data(problem.full());
      planner->getPlannerData(data);
      EXPECT_EQ(size->second, data.numEdges()) << name << " after " << seconds << " s";
      if (name == std::string("rrtconnect")) {
        EXPECT_EQ(size->first, data.numVertices()) << name << " after " << seconds << " s";
      } else {  // all the milestones; PlannerData leaves out those without an edge
        EXPECT_GE(size->first, data.numVertices()) << name << " after " << seconds << " s";
        EXPECT_GT(size->first, 0u) << name;
      }
    }
  }
  EXPECT_FALSE(qp::graphSize(qp::makePlanner("est", problem)));
}
