// QMP on small problems built here from OMPL spaces and lambdas (the
// planner layer sees nothing else); the built-in problems are tested in
// tests/problem.
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include "qmp/error.h"
#include "qmp/planners/qmp.h"
#include "qmp_test_util.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using qmp::planners::QMP;
using namespace qmp_test;  // NOLINT: the test problems

using QMPTest = QuietOmpl;

TEST_F(QMPTest, SolvesHypercube10InFiveOfFiveSeedsWithValidPaths) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    auto levels = hypercube(10);
    QMP planner(levels);
    planner.setSeed(seed);
    ASSERT_NO_FATAL_FAILURE(
        expectSolvesHypercube(planner, levels, 10, kBudget10, "seed " + std::to_string(seed)));
  }
}

TEST_F(QMPTest, SolvesHypercube6WithoutPathLiftingWithTheGraphOrPlainMetricAndConnect) {
  for (int variant = 0; variant < 3; ++variant) {
    auto levels = hypercube(6);
    QMP planner(levels);
    planner.setSeed(11);
    ASSERT_TRUE(planner.params().setParam("lift_path", "0"));
    planner.params().setParam("connect", "graph");  // the paper's connect
    if (variant >= 1) planner.params().setParam("metric", "plain");
    if (variant >= 2) planner.params().setParam("connect", "straight");
    ASSERT_NO_FATAL_FAILURE(
        expectSolvesHypercube(planner, levels, 6, kBudget6, "variant " + std::to_string(variant)));
  }
}

TEST_F(QMPTest, TheRestrictionSearchAloneLiftsANonSpuriousLowerPath) {
  // Every lower path of the hypercube has a feasible section above it, so
  // with lifting off and every growth call of a solved level spent on the
  // restriction, each level above the first connects through it.
  auto levels = hypercube(6);
  QMP planner(levels);
  planner.setSeed(5);
  ASSERT_TRUE(planner.params().setParam("lift_path", "0"));
  ASSERT_TRUE(planner.params().setParam("restriction_share", "1"));
  ASSERT_TRUE(planner.params().setParam("restriction_decay", "inf"));  // no decay
  ASSERT_NO_FATAL_FAILURE(expectSolvesHypercube(planner, levels, 6, kBudget6, "restriction alone"));
  const auto stats = planner.levelStats();
  EXPECT_EQ(stats.front().restrictionIterations, 0u);  // level 1 has no lower path
  for (std::size_t k = 1; k < stats.size(); ++k) {
    EXPECT_GE(stats[k].restrictionConnected, 1u) << "level " << k + 1;
    EXPECT_EQ(stats[k].samples, 0u) << "level " << k + 1;
  }
}

TEST_F(QMPTest, SolvesHypercube8WithExactOrApproximateNearestNodesInAFullTube) {
  // A first tube as wide as the lower space makes every iteration of the
  // restriction one with a full tube: 0 (exact nearest nodes only) and 1
  // (approximate only) both solve, with valid paths, and read back.
  for (const std::string value : {"0", "1"}) {
    auto levels = hypercube(8);
    QMP planner(levels);
    planner.setSeed(5);
    ASSERT_TRUE(planner.params().setParam("restriction_approximate_nn", value));
    ASSERT_TRUE(planner.params().setParam("restriction_tube", "10000"));  // 100 at epsilon 0.01
    EXPECT_EQ(planner.params().getParam("restriction_approximate_nn")->getValue(), value);
    ASSERT_NO_FATAL_FAILURE(expectSolvesHypercube(planner, levels, 8, kBudget8, "value " + value));
  }
}

TEST_F(QMPTest, ASolvedLevelWeightAboveOneGivesASolvedLevelFewerTurns) {
  // R1 < R2 with a full wall at y = 0.5 in R2: level 1 is solved at once,
  // level 2 never. The same seed and the same number of termination
  // checks, with and without solved levels weighed 16 times in the queue.
  double share[2] = {0.0, 0.0};  // level 1's samples / level 2's growth calls
  for (int variant = 0; variant < 2; ++variant) {
    auto levels = std::vector<ob::SpaceInformationPtr>{
        realLevel(1, [](const ob::State*) { return true; }),
        realLevel(2, [](const ob::State* s) { return std::abs(coord(s, 1) - 0.5) > 0.02; })};
    QMP planner(levels);
    planner.setSeed(7);
    ASSERT_TRUE(planner.params().setParam("solved_level_weight", "1"));  // the paper's queue
    if (variant == 1) {
      ASSERT_TRUE(planner.params().setParam("solved_level_weight", "16"));
      EXPECT_EQ(planner.params().getParam("solved_level_weight")->getValue(), "16");
    }
    planner.setProblemDefinition(problem(levels.back(), {0.1, 0.1}, {0.9, 0.9}));
    planner.setup();
    int checks = 0;
    const ob::PlannerTerminationCondition ptc([&checks] { return ++checks > 20000; });
    ASSERT_EQ(planner.solve(ptc), ob::PlannerStatus::TIMEOUT);
    const auto stats = planner.levelStats();
    ASSERT_TRUE(stats[0].solved);
    EXPECT_GE(stats[1].lowerPaths, 1u) << "level 2 got level 1's path";
    share[variant] = static_cast<double>(stats[0].samples) /
                     static_cast<double>(stats[1].samples + stats[1].restrictionIterations);
  }
  EXPECT_LT(share[1], share[0] / 4) << "weighed: " << share[1] << ", paper: " << share[0];
}

namespace {

/// R1 < R2 with a full wall at y = 0.5 in R2: level 1 is solved at once,
/// and level 2's restriction never connects, so the split between it and
/// the roadmap runs all along. Solves (without lifting, seed 3) with these
/// parameters for 20000 termination checks; returns level 2's statistics.
qmp::planners::LevelStats wallLevel2(
    const std::vector<std::pair<std::string, std::string>>& params) {
  auto levels = std::vector<ob::SpaceInformationPtr>{
      realLevel(1, [](const ob::State*) { return true; }),
      realLevel(2, [](const ob::State* s) { return std::abs(coord(s, 1) - 0.5) > 0.02; })};
  QMP planner(levels);
  planner.setSeed(3);
  EXPECT_TRUE(planner.params().setParam("lift_path", "0"));
  for (const auto& [key, value] : params) EXPECT_TRUE(planner.params().setParam(key, value)) << key;
  planner.setProblemDefinition(problem(levels.back(), {0.1, 0.1}, {0.9, 0.9}));
  planner.setup();
  int checks = 0;
  const ob::PlannerTerminationCondition ptc([&checks] { return ++checks > 20000; });
  EXPECT_EQ(planner.solve(ptc), ob::PlannerStatus::TIMEOUT);
  return planner.levelStats()[1];
}

double restrictionWorkShare(const qmp::planners::LevelStats& level) {
  return level.restrictionWork / (level.restrictionWork + level.roadmapWork);
}

}  // namespace

TEST_F(QMPTest, TheRestrictionShareIsAShareOfCheckWork) {
  // The restriction does half of the level's check work with a share of
  // 0.5 and no decay; with a decay after one iteration, far less.
  const qmp::planners::LevelStats level2 =
      wallLevel2({{"restriction_share", "0.5"}, {"restriction_decay", "inf"}});
  ASSERT_GT(level2.samples, 0u);
  ASSERT_GT(level2.restrictionIterations, 0u);
  EXPECT_NEAR(restrictionWorkShare(level2), 0.5, 0.02);
  const qmp::planners::LevelStats decayed =
      wallLevel2({{"restriction_share", "0.5"}, {"restriction_decay", "1"}});
  ASSERT_GT(decayed.restrictionIterations, 0u);
  EXPECT_LT(restrictionWorkShare(decayed), 0.1);
}

TEST_F(QMPTest, RestrictionShareZeroIsThePapersSamplingOnly) {
  auto levels = hypercube(5);
  QMP planner(levels);
  planner.setSeed(2);
  ASSERT_TRUE(planner.params().setParam("restriction_share", "0"));
  ASSERT_TRUE(planner.params().setParam("lift_path", "0"));
  planner.setProblemDefinition(problem(levels.back(), ones(5, 0.0), ones(5, 1.0)));
  planner.setup();
  ASSERT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION)
      << planner.failureReason();
  for (const auto& level : planner.levelStats()) EXPECT_EQ(level.restrictionIterations, 0u);
}

TEST_F(QMPTest, OneLevelIsPrmAndSolvesWhatOmplsPrmSolves) {
  auto si = realLevel(2, mazeValid);
  og::PRM prm(si);
  prm.setProblemDefinition(problem(si, {0.05, 0.5}, {0.95, 0.5}));
  prm.setup();
  ASSERT_EQ(solveWithin(prm, kBudgetMaze), ob::PlannerStatus::EXACT_SOLUTION);

  QMP qmp({si});
  qmp.setSeed(5);
  certifyWith(qmp, si, mazeValid);
  qmp.setProblemDefinition(problem(si, {0.05, 0.5}, {0.95, 0.5}));
  qmp.setup();
  ASSERT_EQ(solveWithin(qmp, kBudgetMaze), ob::PlannerStatus::EXACT_SOLUTION)
      << qmp.failureReason();
  auto path = qmp.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  expectValidPath(*path, si, mazeValid);
}

TEST_F(QMPTest, TheSameSeedGivesTheSamePath) {
  std::vector<std::vector<double>> runs[2];
  for (auto& run : runs) {
    auto levels = hypercube(5);
    QMP planner(levels);
    planner.setSeed(42);
    planner.setProblemDefinition(problem(levels.back(), ones(5, 0.0), ones(5, 1.0)));
    planner.setup();
    ASSERT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION);
    auto path = planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i) {
      std::vector<double> v;
      levels.back()->getStateSpace()->copyToReals(v, path->getState(i));
      run.push_back(v);
    }
  }
  EXPECT_EQ(runs[0], runs[1]);
}

TEST_F(QMPTest, AnUnsolvableProblemTimesOut) {
  // A full wall at x = 0.5: no gap.
  auto si = realLevel(2, [](const ob::State* s) { return std::abs(coord(s, 0) - 0.5) > 0.02; });
  QMP planner({si});
  planner.setProblemDefinition(problem(si, {0.1, 0.5}, {0.9, 0.5}));
  planner.setup();
  EXPECT_EQ(solveWithin(planner, 2000), ob::PlannerStatus::TIMEOUT);
  EXPECT_NE(planner.failureReason().find("timeout"), std::string::npos);
}

TEST_F(QMPTest, AnInvalidStartOrGoalIsReportedAsSuch) {
  auto levels = hypercube(4);
  {
    QMP planner(levels);
    planner.setProblemDefinition(problem(levels.back(), ones(4, 0.5), ones(4, 1.0)));
    planner.setup();
    EXPECT_EQ(solveWithin(planner, 100), ob::PlannerStatus::INVALID_START);
    EXPECT_NE(planner.failureReason().find("start"), std::string::npos);
  }
  {
    QMP planner(levels);
    planner.setProblemDefinition(problem(levels.back(), ones(4, 0.0), ones(4, 0.5)));
    planner.setup();
    EXPECT_EQ(solveWithin(planner, 100), ob::PlannerStatus::INVALID_GOAL);
  }
}

TEST_F(QMPTest, EveryRoadmapEdgeOfTheFullRobotIsValidAndVerticesAreTaggedByLevel) {
  auto levels = hypercube(4);
  QMP planner(levels);
  planner.setSeed(3);
  ASSERT_TRUE(planner.params().setParam("lift_path", "0"));  // make the roadmaps grow by sampling
  planner.setProblemDefinition(problem(levels.back(), ones(4, 0.0), ones(4, 1.0)));
  planner.setup();
  ASSERT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(levels.back());
  planner.getPlannerData(data);
  std::set<int> tags;
  std::size_t checked = 0;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    tags.insert(data.getVertex(i).getTag());
    if (data.getVertex(i).getTag() != 3) continue;
    std::vector<unsigned> out;
    data.getEdges(i, out);
    for (unsigned j : out) {
      if (data.getVertex(j).getTag() != 3) continue;
      EXPECT_TRUE(
          levels.back()->checkMotion(data.getVertex(i).getState(), data.getVertex(j).getState()));
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
  EXPECT_EQ(tags, (std::set<int>{1, 2, 3}));
  const auto stats = planner.levelStats();
  ASSERT_EQ(stats.size(), 3u);
  EXPECT_TRUE(stats.back().solved);
  EXPECT_GT(stats.back().edges, 0u);
  std::size_t top = 0;
  for (unsigned i = 0; i < data.numVertices(); ++i) top += data.getVertex(i).getTag() == 3;
  EXPECT_EQ(top, stats.back().vertices);
}

TEST(QMP, LevelsThatAreNotQuotientsAreRejectedNamingBothSpaces) {
  auto a = realLevel(3, [](const ob::State*) { return true; });
  auto b = realLevel(2, [](const ob::State*) { return true; });
  try {
    QMP planner({a, b});
    FAIL() << "expected InputError";
  } catch (const qmp::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("R3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("R2"), std::string::npos) << msg;
  }
}
