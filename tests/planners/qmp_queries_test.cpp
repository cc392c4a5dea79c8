// QMP's parameters (ranges, mode=paper, the restriction's schedule), several
// queries on kept roadmaps, and goals of several states or sampleable
// regions.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalStates.h>

#include "qmp/error.h"
#include "qmp/planners/qmp.h"
#include "qmp_test_util.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using qmp::planners::QMP;
using namespace qmp_test;  // NOLINT: the test problems

using QMPTest = QuietOmpl;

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
      {"metric", "geodesic"},      {"candidate_factor", ""},
      {"lift_fibre_axes", "on"},   {"lift_order_from_below", "2"}};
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
