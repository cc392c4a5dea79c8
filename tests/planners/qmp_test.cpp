// QMP on small problems built here from OMPL spaces and lambdas (the
// planner layer sees nothing else); the built-in problems are tested in
// tests/problem.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include "qmp/error.h"
#include "qmp/planners/qmp.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using qmp::planners::QMP;

namespace {

double coord(const ob::State* s, unsigned i) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values[i];
}

/// The hypercube corridor of OMPL's multilevel demos on the first n coords.
bool hypercubeValid(const ob::State* s, unsigned n, double w = 0.1) {
  int k = -1;
  for (unsigned i = 0; i < n; ++i)
    if (coord(s, i) > w) k = int(i);
  for (int i = 0; i < k; ++i)
    if (coord(s, unsigned(i)) < 1.0 - w) return false;
  return true;
}

ob::SpaceInformationPtr realLevel(unsigned n, std::function<bool(const ob::State*)> valid,
                                  double lo = 0.0, double hi = 1.0, double resolution = 0.005) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  space->setBounds(lo, hi);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [si = si.get(), valid](const ob::State* s) { return si->satisfiesBounds(s) && valid(s); });
  si->setStateValidityCheckingResolution(resolution);
  si->setup();
  return si;
}

std::vector<ob::SpaceInformationPtr> hypercube(unsigned N) {
  std::vector<ob::SpaceInformationPtr> levels;
  for (unsigned n = 2; n <= N; ++n) {
    levels.push_back(realLevel(n, [n](const ob::State* s) { return hypercubeValid(s, n); }));
  }
  return levels;
}

/// A 2-D maze: three walls of thickness 0.02 with alternating gaps.
bool mazeValid(const ob::State* s) {
  const double x = coord(s, 0), y = coord(s, 1);
  for (int i = 1; i <= 3; ++i) {
    const double wx = 0.25 * i;
    const bool gapLow = (i % 2) == 1;
    if (std::abs(x - wx) < 0.01) {
      if (gapLow ? y > 0.1 : y < 0.9) return false;
    }
  }
  return true;
}

ob::ProblemDefinitionPtr problem(const ob::SpaceInformationPtr& si, std::vector<double> start,
                                 std::vector<double> goal) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
  s = start;
  g = goal;
  pdef->setStartAndGoalStates(s, g);
  return pdef;
}

/// Every state valid and every segment valid under the full robot's motion
/// validator at a 1 mm re-check.
void expectValidPath(const og::PathGeometric& path, const ob::SpaceInformationPtr& si,
                     const std::function<bool(const ob::State*)>& valid) {
  ASSERT_GE(path.getStateCount(), 2u);
  auto s = si->allocState();
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const double d = si->distance(path.getState(i), path.getState(i + 1));
    const int steps = std::max(1, int(std::ceil(d / 0.001)));
    for (int j = 0; j <= steps; ++j) {
      si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(j) / steps,
                                       s);
      ASSERT_TRUE(valid(s)) << "segment " << i << " step " << j;
    }
  }
  si->freeState(s);
}

/// The first segment that fails a 1 mm re-check, or -1.
int firstInvalidSegment(const og::PathGeometric& path, const ob::SpaceInformationPtr& si,
                        const std::function<bool(const ob::State*)>& valid) {
  ob::ScopedState<> s(si->getStateSpace());
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const double d = si->distance(path.getState(i), path.getState(i + 1));
    const int steps = std::max(1, int(std::ceil(d / 0.001)));
    for (int j = 0; j <= steps; ++j) {
      si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(j) / steps,
                                       s.get());
      if (!valid(s.get())) return int(i);
    }
  }
  return -1;
}

/// Discrete motion checks can clip an obstacle's corner by less than
/// their step; the certifier makes QMP return only paths that pass the
/// 1 mm re-check, as problem/ does with its certifier.
void certifyWith(QMP& planner, const ob::SpaceInformationPtr& si,
                 std::function<bool(const ob::State*)> valid) {
  planner.setPathCertifier(
      [si, valid](const og::PathGeometric& path) { return firstInvalidSegment(path, si, valid); });
}

std::vector<double> ones(unsigned n, double v) { return std::vector<double>(n, v); }

// Termination checks per solve, about ten times what the slowest run of
// these seeds took (6-D: 197468 with the restriction alone; 8-D: 169;
// 10-D: 509; the maze: 1415 for OMPL's PRM).
constexpr unsigned kBudget6 = 2000000;
constexpr unsigned kBudget8 = 20000;
constexpr unsigned kBudget10 = 20000;
constexpr unsigned kBudgetMaze = 20000;

/// Solves with a budget of `checks` evaluations of the termination
/// condition (the planner checks it once per growth and once per
/// connection), so that a run does not depend on the clock.
ob::PlannerStatus solveWithin(ob::Planner& planner, unsigned checks) {
  ob::IterationTerminationCondition budget(checks);
  return planner.solve(budget);
}

/// Certifies at 1 mm, solves the n-D hypercube from all 0 to all 1 within
/// `checks` termination checks and checks the path; `what` names the case.
void expectSolvesHypercube(QMP& planner, const std::vector<ob::SpaceInformationPtr>& levels,
                           unsigned n, unsigned checks, const std::string& what) {
  const auto valid = [n](const ob::State* s) { return hypercubeValid(s, n); };
  certifyWith(planner, levels.back(), valid);
  planner.setProblemDefinition(problem(levels.back(), ones(n, 0.0), ones(n, 1.0)));
  planner.setup();
  ASSERT_EQ(solveWithin(planner, checks), ob::PlannerStatus::EXACT_SOLUTION)
      << what << ": " << planner.failureReason();
  auto path = planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  expectValidPath(*path, levels.back(), valid);
}

class QuietOmpl : public ::testing::Test {
 protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

}  // namespace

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

// --- parameters -------------------------------------------------------------

TEST(QMP, EveryParameterHasARangeAndValuesOutsideItAreInputErrorsNamingIt) {
  QMP planner(hypercube(3));
  std::vector<std::string> names;
  planner.params().getParamNames(names);
  EXPECT_GE(names.size(), 20u);
  for (const auto& name : names) {
    EXPECT_FALSE(planner.params().getParam(name)->getRangeSuggestion().empty()) << name;
  }
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"restriction_share", "-1"}, {"epsilon", "0"},
      {"epsilon", "-1"},           {"side_step_tries", "-5"},
      {"epsilon", "abc"},          {"epsilon", "nan"},
      {"nearest_neighbors", "0"},  {"nearest_neighbors", "5x"},
      {"path_bias", "1.5"},        {"restriction_max_doublings", "31"},
      {"lift_path", "yes"},        {"mode", "fast"},
      {"metric", "geodesic"},      {"candidate_factor", ""}};
  for (const auto& [key, value] : bad) {
    const std::string before = planner.params().getParam(key)->getValue();
    try {
      planner.params().setParam(key, value);
      ADD_FAILURE() << key << "=" << value << " was accepted";
    } catch (const qmp::InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("'" + key + "'"), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    EXPECT_EQ(planner.params().getParam(key)->getValue(), before) << key << " changed";
  }
  EXPECT_TRUE(planner.params().setParam("nearest_neighbors", "7"));
  EXPECT_EQ(planner.settings().nearestNeighbors, 7u);
  EXPECT_TRUE(planner.params().setParam("epsilon", "0.25"));
  EXPECT_DOUBLE_EQ(planner.settings().epsilon, 0.25);
  EXPECT_TRUE(planner.params().setParam("restriction_decay", "inf"));
  EXPECT_EQ(planner.params().getParam("restriction_decay")->getValue(), "inf");
}

TEST(QMP, SetSettingsChecksTheRangesAndChangesNothingOnAnError) {
  QMP planner(hypercube(3));
  qmp::planners::QMPSettings s = planner.settings();
  s.restriction.share = 2.0;
  s.nearestNeighbors = 3;
  EXPECT_THROW(planner.setSettings(s), qmp::InputError);
  EXPECT_EQ(planner.settings().nearestNeighbors, 10u);
  s.restriction.share = 0.5;
  planner.setSettings(s);
  EXPECT_EQ(planner.params().getParam("restriction_share")->getValue(), "0.5");
  EXPECT_EQ(planner.params().getParam("nearest_neighbors")->getValue(), "3");
}

TEST(QMP, ModePaperTurnsOffEveryPartBeyondThePaper) {
  QMP planner(hypercube(3));
  auto& p = planner.params();
  EXPECT_EQ(p.getParam("mode")->getValue(), "default");
  ASSERT_TRUE(p.setParam("mode", "paper"));
  EXPECT_EQ(p.getParam("mode")->getValue(), "paper");
  EXPECT_EQ(p.getParam("restriction_share")->getValue(), "0");
  EXPECT_EQ(p.getParam("lift_path")->getValue(), "0");
  EXPECT_EQ(p.getParam("connect")->getValue(), "graph");
  EXPECT_EQ(p.getParam("metric")->getValue(), "graph");
  EXPECT_EQ(p.getParam("solved_level_weight")->getValue(), "1");
  EXPECT_EQ(p.getParam("connect_within_component")->getValue(), "1");
  EXPECT_TRUE(planner.settings().isPaper());
  ASSERT_TRUE(p.setParam("lift_path", "1"));  // one part back: no longer the paper's
  EXPECT_EQ(p.getParam("mode")->getValue(), "default");
  ASSERT_TRUE(p.setParam("mode", "default"));
  EXPECT_EQ(p.getParam("restriction_share")->getValue(), "0.95");
  EXPECT_EQ(p.getParam("connect")->getValue(), "straight");
  EXPECT_EQ(p.getParam("solved_level_weight")->getValue(), "4");
}

TEST_F(QMPTest, ModePaperSolvesHypercube6WithoutRestrictionSearchOrLifting) {
  auto levels = hypercube(6);
  QMP planner(levels);
  planner.setSeed(3);
  ASSERT_TRUE(planner.params().setParam("mode", "paper"));
  ASSERT_NO_FATAL_FAILURE(expectSolvesHypercube(planner, levels, 6, kBudget6, "paper"));
  for (const auto& level : planner.levelStats()) {
    EXPECT_EQ(level.restrictionIterations, 0u);
    EXPECT_EQ(level.lifts, 0u);
  }
}

TEST(RestrictionSchedule, TheShareDecaysAndTheTubeDoublesUpToTheExtent) {
  qmp::planners::RestrictionSchedule r;  // share 0.95, decay 20000, tube 6, widen 2000, 12
  EXPECT_DOUBLE_EQ(r.shareAt(0), 0.95);
  EXPECT_DOUBLE_EQ(r.shareAt(20000), 0.475);
  const double eps = 0.01, extent = 1.0;
  EXPECT_DOUBLE_EQ(r.tubeAt(0, eps, extent), 0.06);
  EXPECT_DOUBLE_EQ(r.tubeAt(1999, eps, extent), 0.06);
  EXPECT_DOUBLE_EQ(r.tubeAt(2000, eps, extent), 0.12);
  EXPECT_DOUBLE_EQ(r.tubeAt(8000, eps, extent), 0.96);
  EXPECT_DOUBLE_EQ(r.tubeAt(10000, eps, extent), 1.0);  // 1.92, capped at the extent
  EXPECT_FALSE(r.fullAt(9999, eps, extent));            // 0.06 needs 5 doublings to pass 1
  EXPECT_TRUE(r.fullAt(10000, eps, extent));
  r.maxDoublings = 2;
  EXPECT_DOUBLE_EQ(r.tubeAt(100000, eps, extent), 0.24);
  EXPECT_TRUE(r.fullAt(4000, eps, extent));  // as wide as it gets
  r.widen = 0;
  EXPECT_DOUBLE_EQ(r.tubeAt(100000, eps, extent), 0.06);
  EXPECT_FALSE(r.fullAt(100000, eps, extent));
}

// --- queries and goals ------------------------------------------------------

namespace {

/// The path's first and last states.
std::pair<std::vector<double>, std::vector<double>> ends(const QMP& planner,
                                                         const ob::SpaceInformationPtr& si) {
  const auto* path = planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  std::vector<double> a, b;
  si->getStateSpace()->copyToReals(a, path->getState(0));
  si->getStateSpace()->copyToReals(b, path->getState(path->getStateCount() - 1));
  return {a, b};
}

/// Each level's roadmap vertices (PlannerData tags them by level), as the
/// reals of the level's own space: level t of the hypercube is R^(t+1) (the
/// rest is the start's, which PlannerData lifts them with).
std::map<int, std::vector<std::vector<double>>> roadmapStates(const QMP& planner,
                                                              const ob::SpaceInformationPtr& si) {
  ob::PlannerData data(si);
  planner.getPlannerData(data);
  std::map<int, std::vector<std::vector<double>>> out;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    std::vector<double> v;
    si->getStateSpace()->copyToReals(v, data.getVertex(i).getState());
    const int tag = data.getVertex(i).getTag();
    v.resize(std::min<std::size_t>(v.size(), static_cast<std::size_t>(tag) + 1));
    out[tag].push_back(v);
  }
  return out;
}

/// The hypercube's corridor region around all 1: states within `radius`
/// of it along the last coordinate's edge, drawn uniformly on that segment.
class CornerRegion : public ob::GoalSampleableRegion {
 public:
  CornerRegion(const ob::SpaceInformationPtr& si, unsigned n)
      : ob::GoalSampleableRegion(si), n_(n) {
    setThreshold(1e-9);
  }
  double distanceGoal(const ob::State* s) const override {
    // Distance to the segment {1, ..., 1, t}, t in [0.9, 1].
    double d2 = 0.0;
    for (unsigned i = 0; i + 1 < n_; ++i) d2 += std::pow(coord(s, i) - 1.0, 2);
    const double last = coord(s, n_ - 1);
    if (last < 0.9) d2 += std::pow(0.9 - last, 2);
    if (last > 1.0) d2 += std::pow(last - 1.0, 2);
    return std::sqrt(d2);
  }
  void sampleGoal(ob::State* s) const override {
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i + 1 < n_; ++i) v->values[i] = 1.0;
    v->values[n_ - 1] = rng_.uniformReal(0.9, 1.0);
  }
  unsigned maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  unsigned n_;
  mutable ompl::RNG rng_{7};
};

}  // namespace

TEST_F(QMPTest, ASecondQueryReusesTheRoadmapsAndAnswersTheNewStartAndGoal) {
  const unsigned n = 5;
  auto levels = hypercube(n);
  const auto valid = [n](const ob::State* s) { return hypercubeValid(s, n); };
  QMP planner(levels);
  planner.setSeed(6);
  certifyWith(planner, levels.back(), valid);
  planner.setProblemDefinition(problem(levels.back(), ones(n, 0.0), ones(n, 1.0)));
  planner.setup();
  ASSERT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION);
  const auto first = planner.levelStats();
  const auto firstRoadmaps = roadmapStates(planner, levels.back());

  // Back again, with a new problem definition and no clear().
  std::vector<double> mid = ones(n, 1.0);
  mid[n - 1] = 0.05;  // on the corridor's last leg
  planner.setProblemDefinition(problem(levels.back(), ones(n, 1.0), mid));
  ASSERT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION)
      << planner.failureReason();
  auto [a, b] = ends(planner, levels.back());
  EXPECT_EQ(a, ones(n, 1.0));
  EXPECT_EQ(b, mid);
  const auto second = planner.levelStats();
  ASSERT_EQ(second.size(), first.size());
  // Every level's first roadmap is still there, the same vertices first.
  const auto secondRoadmaps = roadmapStates(planner, levels.back());
  ASSERT_EQ(secondRoadmaps.size(), firstRoadmaps.size());
  for (const auto& [tag, states] : firstRoadmaps) {
    const auto& now = secondRoadmaps.at(tag);
    ASSERT_GE(now.size(), states.size() + 2) << "level " << tag;
    EXPECT_TRUE(std::equal(states.begin(), states.end(), now.begin())) << "level " << tag;
  }
  expectValidPath(*planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>(),
                  levels.back(), valid);

  // clearQuery() with the same problem definition, its start changed.
  planner.clearQuery();
  auto pdef = planner.getProblemDefinition();
  pdef->clearStartStates();
  ob::ScopedState<> start(levels.back()->getStateSpace());
  start = ones(n, 0.0);
  pdef->addStartState(start);
  ASSERT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION)
      << planner.failureReason();
  std::tie(a, b) = ends(planner, levels.back());
  EXPECT_EQ(a, ones(n, 0.0));
  EXPECT_EQ(b, mid);
  EXPECT_EQ(pdef->getSolutionCount(), 1u) << "the old query's path was dropped";
}

TEST_F(QMPTest, GoalStatesWithAnInvalidAndTwoValidGoalsEndsAtAValidOne) {
  const unsigned n = 4;
  auto levels = hypercube(n);
  QMP planner(levels);
  planner.setSeed(2);
  auto pdef = std::make_shared<ob::ProblemDefinition>(levels.back());
  ob::ScopedState<> s(levels.back()->getStateSpace());
  s = ones(n, 0.0);
  pdef->addStartState(s);
  auto goals = std::make_shared<ob::GoalStates>(levels.back());
  std::vector<std::vector<double>> targets = {ones(n, 0.5), ones(n, 1.0), ones(n, 1.0)};
  targets[2][n - 1] = 0.5;  // 1, 1, 1, 0.5: on the last leg
  for (const auto& t : targets) {
    s = t;
    goals->addState(s);
  }
  pdef->setGoal(goals);
  planner.setProblemDefinition(pdef);
  planner.setup();
  ASSERT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION)
      << planner.failureReason();
  const auto [a, b] = ends(planner, levels.back());
  EXPECT_EQ(a, ones(n, 0.0));
  EXPECT_TRUE(b == targets[1] || b == targets[2]);
  EXPECT_GE(planner.levelStats().back().vertices, 4u);  // the start and three goals
  expectValidPath(*pdef->getSolutionPath()->as<og::PathGeometric>(), levels.back(),
                  [n](const ob::State* st) { return hypercubeValid(st, n); });

  // All goals invalid: INVALID_GOAL, naming the goal.
  QMP other(levels);
  auto bad = std::make_shared<ob::ProblemDefinition>(levels.back());
  s = ones(n, 0.0);
  bad->addStartState(s);
  auto badGoals = std::make_shared<ob::GoalStates>(levels.back());
  s = ones(n, 0.5);
  badGoals->addState(s);
  bad->setGoal(badGoals);
  other.setProblemDefinition(bad);
  other.setup();
  EXPECT_EQ(solveWithin(other, 100), ob::PlannerStatus::INVALID_GOAL);
  EXPECT_NE(other.failureReason().find("goal"), std::string::npos);
}

TEST_F(QMPTest, ASampleableGoalRegionIsSampledAndProjectedOntoTheLowerLevels) {
  const unsigned n = 5;
  auto levels = hypercube(n);
  QMP planner(levels);
  planner.setSeed(4);
  ASSERT_TRUE(planner.params().setParam("goal_samples", "3"));
  auto pdef = std::make_shared<ob::ProblemDefinition>(levels.back());
  ob::ScopedState<> s(levels.back()->getStateSpace());
  s = ones(n, 0.0);
  pdef->addStartState(s);
  auto region = std::make_shared<CornerRegion>(levels.back(), n);
  pdef->setGoal(region);
  planner.setProblemDefinition(pdef);
  planner.setup();
  ASSERT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION)
      << planner.failureReason();
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  EXPECT_TRUE(region->isSatisfied(path->getState(path->getStateCount() - 1)));
  // Three goal vertices on every level (with the start: at least four).
  for (const auto& level : planner.levelStats()) EXPECT_GE(level.vertices, 4u);
  expectValidPath(*path, levels.back(), [n](const ob::State* st) { return hypercubeValid(st, n); });
}
