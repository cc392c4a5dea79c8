// problem::plan: the query of `qmp plan` as a library call.
#include <memory>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "plan_test_util.h"
#include "qmp/error.h"
#include "qmp/problem/load.h"
#include "qmp/problem/plan.h"
#include "qmp/problem/planner_factory.h"

namespace qp = qmp::problem;

namespace {

using qmp::test::expectNear;
using qmp::test::kDoubleL;

}  // namespace

TEST(Plan, TheDoubleLWithItsFilesSeedGivesTheSamePathTwice) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qp::Problem problem = qp::load(kDoubleL);
  ASSERT_TRUE(problem.seed.has_value());
  const qp::PlanResult first = qp::plan(problem);
  const qp::PlanResult second = qp::plan(problem);
  ASSERT_TRUE(first.solved()) << first.status << ": " << first.reason;
  EXPECT_EQ(first.seed, *problem.seed);
  EXPECT_EQ(first.planner, "qmp");
  EXPECT_TRUE(first.simplified) << first.simplifyNote;
  EXPECT_EQ(first.path, second.path);
  EXPECT_EQ(first.rawPath, second.rawPath);
  ASSERT_GE(first.path.size(), 2u);
  expectNear(first.path.front(), problem.start);
  expectNear(first.path.back(), problem.goal);
  ASSERT_TRUE(first.length && first.rawLength);
  EXPECT_LE(*first.length, *first.rawLength + 1e-9);
  EXPECT_NEAR(first.certificateResolution, 0.002, 1e-12);
  ASSERT_EQ(first.levels.size(), problem.levels.size());
  for (std::size_t k = 0; k < first.levels.size(); ++k) {
    EXPECT_EQ(first.levels[k].name, problem.levels[k].name);
    EXPECT_GT(first.levels[k].vertices, 0u);
  }
}

TEST(Plan, TheRequestSetsThePlannerSeedAndTimeLimit) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qp::Problem problem = qp::load("builtin:hypercube-4");
  qp::PlanRequest request;
  request.planner = "rrtconnect";
  request.timeLimit = 60.0;
  request.seed = 7;
  request.simplify = false;
  // RRTConnect draws from ompl::RNG, which this process has not seeded, so
  // its path may or may not pass the finer certificate.
  const qp::PlanResult result = qp::plan(problem, request);
  ASSERT_TRUE(result.status == "solved" || result.status == "uncertified")
      << result.status << ": " << result.reason;
  ASSERT_FALSE(result.rawPath.empty());
  EXPECT_EQ(result.planner, "rrtconnect");
  EXPECT_EQ(result.seed, 7u);
  EXPECT_DOUBLE_EQ(result.timeLimit, 60.0);
  EXPECT_FALSE(result.simplified);
  EXPECT_EQ(result.path, result.rawPath);
  ASSERT_EQ(result.levels.size(), 1u);
  EXPECT_TRUE(result.levels[0].edges.has_value());
}

TEST(Plan, AStartInCollisionOrOutOfBoundsIsReportedNotPlanned) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  qp::Problem problem = qp::load(kDoubleL);
  problem.start = {-0.1, -5.0, 0.0, 0.0, 0.0, 0.0, 1.0};  // inside the wall
  qp::PlanResult result = qp::plan(problem);
  EXPECT_EQ(result.status, "invalid start");
  EXPECT_EQ(result.reason.rfind("the start state is in collision: ", 0), 0u) << result.reason;
  EXPECT_NE(result.reason.find("wall-left-of-hole"), std::string::npos) << result.reason;
  EXPECT_FALSE(result.solved());
  EXPECT_TRUE(result.path.empty());

  problem = qp::load(kDoubleL);
  problem.goal = {100.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0};
  result = qp::plan(problem);
  EXPECT_EQ(result.status, "invalid goal");
  EXPECT_EQ(result.reason, "the goal state is outside the bounds of the base or the joint limits");
}

TEST(Plan, BadRequestsAreInputErrors) {
  const qp::Problem problem = qp::load("builtin:hypercube-4");
  qp::PlanRequest request;
  request.timeLimit = 0.0;
  EXPECT_THROW(qp::plan(problem, request), qmp::InputError);
  request.timeLimit = 1.0;
  request.planner = "nosuch";
  EXPECT_THROW(qp::plan(problem, request), qmp::InputError);
  request.planner = "qmp";
  request.params = {{"nosuch", "1"}};
  EXPECT_THROW(qp::plan(problem, request), qmp::InputError);
}

TEST(Plan, ACertificationThatIsStoppedSaysSoAndIsNotValid) {
  const qp::Problem problem = qp::load(kDoubleL);
  ompl::geometric::PathGeometric path(problem.full());
  path.append(problem.startState().get());
  path.append(problem.goalState().get());
  const qp::Certificate stopped = problem.certify(path, [] { return true; });
  EXPECT_FALSE(stopped.valid);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_NE(stopped.reason.find("time limit"), std::string::npos) << stopped.reason;
  // Not stopped, the straight line through the wall fails on its segment.
  const qp::Certificate full = problem.certify(path, [] { return false; });
  EXPECT_FALSE(full.valid);
  EXPECT_FALSE(full.stopped);
  EXPECT_EQ(full.segment, 0);
}

TEST(Plan, AProgressCallbackIsOptionalAndAPlainCertifierIgnoresTheStop) {
  qp::Problem problem = qp::load("builtin:hypercube-4");
  int calls = 0;
  problem.certify = [&calls](const ompl::geometric::PathGeometric&) {
    ++calls;
    qp::Certificate c;
    c.valid = true;
    c.resolution = 0.5;
    return c;
  };
  qp::PlanRequest request;
  request.seed = 3;
  request.timeLimit = 60.0;
  const qp::PlanResult result = qp::plan(problem, request);
  ASSERT_TRUE(result.solved()) << result.status << ": " << result.reason;
  EXPECT_GE(calls, 2);  // the raw path and the simplified one
  EXPECT_DOUBLE_EQ(result.certificateResolution, 0.5);
}

namespace {

/// A certifier that passes paths checked without a stop condition (QMP's
/// own checks while it plans) and, with one, passes the first `passes`
/// paths and then reports that the time limit stopped it.
qp::Certifier stoppedAfter(int passes) {
  auto calls = std::make_shared<int>(0);
  return qp::Certifier::stoppable(
      [calls, passes](const ompl::geometric::PathGeometric&, const qp::Certifier::Stop& stop) {
        qp::Certificate c;
        c.resolution = 0.5;
        if (!stop || (*calls)++ < passes) {
          c.valid = true;
          return c;
        }
        c.stopped = true;
        c.reason = "stopped by the time limit after 0 of 3 segments";
        return c;
      });
}

}  // namespace

TEST(Plan, ACertificationStoppedByTheTimeLimitLeavesThePathUncertified) {
  qp::Problem problem = qp::load("builtin:hypercube-4");
  problem.certify = stoppedAfter(0);
  qp::PlanRequest request;
  request.seed = 5;
  request.timeLimit = 60.0;
  const qp::PlanResult result = qp::plan(problem, request);
  EXPECT_EQ(result.status, "uncertified");
  EXPECT_EQ(result.reason.rfind("time limit reached during certification", 0), 0u) << result.reason;
  EXPECT_FALSE(result.certified);
  EXPECT_FALSE(result.solved());
  EXPECT_FALSE(result.simplified);
  EXPECT_FALSE(result.rawPath.empty());
}

TEST(Plan, ASimplificationStoppedByTheTimeLimitReportsTheRawPath) {
  qp::Problem problem = qp::load("builtin:hypercube-4");
  problem.certify = stoppedAfter(1);  // the raw path passes, the shorter one is stopped
  qp::PlanRequest request;
  request.seed = 5;
  request.timeLimit = 60.0;
  const qp::PlanResult result = qp::plan(problem, request);
  ASSERT_TRUE(result.solved()) << result.status << ": " << result.reason;
  EXPECT_FALSE(result.simplified);
  EXPECT_NE(result.simplifyNote.find("time limit"), std::string::npos) << result.simplifyNote;
  EXPECT_EQ(result.path, result.rawPath);
}

TEST(Plan, AnOptimizingPlannerLeavesPartOfTheLimitAndItsPathIsCertified) {
  // QMP*, PRM* and RRT* plan until their termination condition; without
  // the time left to it, the certification would start at the limit and
  // stop at once. Whether OMPL's planners solve the corridor in 1.5 s is
  // not what is checked; a path they return must be certified. (A process
  // stalled for longer than the 0.5 s left, on a loaded machine, fails it.)
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const qp::Problem problem = qp::load("builtin:hypercube-4");
  for (const std::string name : {"qmpstar", "prmstar", "rrtstar"}) {
    SCOPED_TRACE(name);
    qp::PlanRequest request;
    request.planner = name;
    request.timeLimit = 2.0;
    request.seed = 3;
    const qp::PlanResult result = qp::plan(problem, request);
    EXPECT_NE(result.status, "uncertified")
        << result.reason << " (planned " << result.time << " s)";
    EXPECT_LT(result.time, 2.0);
    if (name == "qmpstar") {
      ASSERT_TRUE(result.solved()) << result.status << ": " << result.reason;
      EXPECT_GE(result.time, 0.9 * qp::planningTime(2.0)) << "it stopped early";
    }
    if (!result.solved()) continue;
    expectNear(result.path.front(), problem.start);
    expectNear(result.path.back(), problem.goal);
  }
}
