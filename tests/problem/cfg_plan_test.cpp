// OMPL.app .cfg problems planned end to end: read, built on automatic
// levels, planned with QMP and certified. The fixtures (tests/problem/data/
// cfg/) are a box robot (COLLADA) and a wall with a hole (STL).
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "qmp/problem/build.h"
#include "qmp/problem/planner_factory.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace qp = qmp::problem;

namespace {

const std::string kData = QMP_SOURCE_DIR "/tests/problem/data/cfg/";

struct Expected {
  std::string file;
  std::vector<qp::Level::Kind> kinds;
  std::vector<unsigned> dimensions;
};

class CfgPlan : public ::testing::TestWithParam<Expected> {};

std::vector<double> reals(const ob::SpaceInformation& si, const ob::State* state) {
  std::vector<double> v;
  si.getStateSpace()->copyToReals(v, state);
  return v;
}

}  // namespace

TEST_P(CfgPlan, QmpSolvesItOnAutomaticLevelsWithACertifiedPath) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const Expected& expected = GetParam();
  const qp::Problem problem = qp::loadProblemFile(kData + expected.file);

  ASSERT_EQ(problem.levels.size(), expected.kinds.size());
  for (std::size_t k = 0; k < problem.levels.size(); ++k) {
    EXPECT_EQ(problem.levels[k].kind, expected.kinds[k]) << "level " << k + 1;
    EXPECT_EQ(problem.levels[k].si->getStateDimension(), expected.dimensions[k])
        << "level " << k + 1;
  }

  qp::PlannerOptions options;
  options.seed = 7;
  auto planner = qp::makePlanner("qmp", problem, options);
  auto pdef = std::make_shared<ob::ProblemDefinition>(problem.full());
  pdef->setStartAndGoalStates(problem.startState(), problem.goalState());
  planner->setProblemDefinition(pdef);
  planner->setup();
  ASSERT_EQ(planner->solve(120.0), ob::PlannerStatus::EXACT_SOLUTION);

  const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  const qp::Certificate cert = problem.certify(path);
  EXPECT_TRUE(cert.valid) << cert.reason;
  EXPECT_GT(cert.checks, path.getStateCount());
  const ob::SpaceInformation& si = *problem.full();
  EXPECT_EQ(reals(si, path.getState(0)), problem.start);
  const std::vector<double> last = reals(si, path.getState(path.getStateCount() - 1));
  ASSERT_EQ(last.size(), problem.goal.size());
  for (std::size_t i = 0; i < last.size(); ++i) EXPECT_NEAR(last[i], problem.goal[i], 1e-9);
  // The wall is at x = 0: the path goes from x = 4 to x = -4 through it.
  EXPECT_GT(problem.start[0], 0.25);
  EXPECT_LT(problem.goal[0], -0.25);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, CfgPlan,
    ::testing::Values(
        Expected{"box_through_hole.cfg", {qp::Level::Kind::Sphere, qp::Level::Kind::Full}, {3, 6}},
        Expected{"slot_2d.cfg", {qp::Level::Kind::Disk, qp::Level::Kind::Full}, {2, 3}}),
    [](const auto& info) { return info.index == 0 ? std::string("SE3") : std::string("SE2"); });
