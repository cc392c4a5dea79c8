// QMP* (QMPstar): QMP with PRM*'s connections that keeps improving its
// path until the termination condition; and QMP itself, unchanged by it.
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/geometric/PathGeometric.h>

#include "qmp/planners/qmp.h"
#include "qmp_test_util.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using qmp::planners::QMP;
using namespace qmp_test;  // NOLINT: the test problems

using QMPStarTest = QuietOmpl;

namespace {

/// What a seeded run of QMP leaves: vertices and edges per level, the
/// raw path's length and its state count.
struct Fingerprint {
  std::vector<std::size_t> vertices, edges;
  double length{0.0};
  std::size_t states{0};
};

Fingerprint runHypercube4(const std::string& mode, unsigned seed) {
  auto levels = hypercube(4);
  QMP planner(levels);
  planner.setSeed(seed);
  EXPECT_TRUE(planner.params().setParam("mode", mode));
  planner.setProblemDefinition(problem(levels.back(), ones(4, 0.0), ones(4, 1.0)));
  planner.setup();
  EXPECT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION);
  Fingerprint f;
  for (const auto& s : planner.levelStats()) {
    f.vertices.push_back(s.vertices);
    f.edges.push_back(s.edges);
  }
  auto path = planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  f.length = path->length();
  f.states = path->getStateCount();
  return f;
}

}  // namespace

TEST_F(QMPStarTest, QmpWithoutTheStarStrategyPlansAsBeforeInBothModes) {
  // Seeded runs of QMP on the 4-D hypercube as recorded with the star
  // strategy off: its PRM* connections and its search after the first path
  // are all behind it, so mode=paper and the default keep every vertex,
  // edge and path. (The default's top level has one vertex and edge fewer
  // than before a lifted step reused its computed length.)
  struct Expected {
    const char* mode;
    unsigned seed;
    std::vector<std::size_t> vertices, edges;
    double length;
    std::size_t states;
  };
  const std::vector<Expected> expected = {
      {"paper", 1, {30, 439, 2881}, {77, 1507, 5381}, 4.0328318967439234, 39},
      {"paper", 2, {12, 51, 142}, {25, 102, 250}, 3.7883175902159891, 11},
      {"paper", 3, {30, 194, 1073}, {73, 522, 2055}, 4.3233505358185624, 24},
      {"default", 1, {30, 9, 9}, {77, 8, 8}, 3.9095430232804986, 9},
      {"default", 2, {12, 6, 6}, {25, 5, 5}, 3.924131353537804, 6},
      {"default", 3, {30, 8, 8}, {73, 7, 7}, 3.8845475870003066, 8}};
  for (const Expected& e : expected) {
    SCOPED_TRACE(std::string(e.mode) + " seed " + std::to_string(e.seed));
    const Fingerprint f = runHypercube4(e.mode, e.seed);
    EXPECT_EQ(f.vertices, e.vertices);
    EXPECT_EQ(f.edges, e.edges);
    EXPECT_NEAR(f.length, e.length, 1e-9);
    EXPECT_EQ(f.states, e.states);
  }
}

namespace {

/// R1 < R2, a wall 0.48 <= y <= 0.52 with a gap at 0.2 < x < 0.3: from
/// (0.1, 0.1) to (0.9, 0.9) the shortest path runs by the gap's corners
/// (0.3, 0.48) and (0.3, 0.52).
bool gapValid(const ob::State* s) {
  return std::abs(coord(s, 1) - 0.5) > 0.02 || std::abs(coord(s, 0) - 0.25) < 0.05;
}
const double kGapOptimum = std::hypot(0.2, 0.38) + 0.04 + std::hypot(0.6, 0.38);

std::vector<ob::SpaceInformationPtr> gapLevels() {
  return {realLevel(1, [](const ob::State*) { return true; }), realLevel(2, gapValid)};
}

/// A QMP* run on the gap problem with `checks` termination checks: the
/// best path's length (+inf if none) and the vertices of each level.
struct StarRun {
  double cost{std::numeric_limits<double>::infinity()};
  std::vector<std::size_t> vertices;
  ob::PlannerStatus status;
};

StarRun runGap(unsigned seed, unsigned checks, const std::string& mode = "default") {
  auto levels = gapLevels();
  qmp::planners::QMPstar planner(levels);
  planner.setSeed(seed);
  EXPECT_TRUE(planner.params().setParam("mode", mode));
  certifyWith(planner, levels.back(), gapValid);
  planner.setProblemDefinition(problem(levels.back(), {0.1, 0.1}, {0.9, 0.9}));
  planner.setup();
  StarRun run;
  run.status = solveWithin(planner, checks);
  for (const auto& s : planner.levelStats()) run.vertices.push_back(s.vertices);
  const auto& pdef = planner.getProblemDefinition();
  if (pdef->hasExactSolution()) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    expectValidPath(*path, levels.back(), gapValid);
    run.cost = path->length();
    EXPECT_NEAR(planner.bestCost(), run.cost, 1e-9);
  }
  return run;
}

}  // namespace

TEST_F(QMPStarTest, IsQmpWithTheStarStrategyAsAnOptimizingPlanner) {
  auto levels = gapLevels();
  qmp::planners::QMPstar star(levels);
  EXPECT_EQ(star.getName(), "QMPstar");
  EXPECT_TRUE(star.starStrategy());
  EXPECT_TRUE(star.getSpecs().optimizingPaths);
  EXPECT_TRUE(star.getSpecs().canReportIntermediateSolutions);
  EXPECT_EQ(star.getPlannerProgressProperties().count("best cost REAL"), 1u);
  QMP plain(levels);
  EXPECT_FALSE(plain.starStrategy());
  EXPECT_FALSE(plain.getSpecs().optimizingPaths);
  EXPECT_EQ(plain.getPlannerProgressProperties().count("best cost REAL"), 0u);
  EXPECT_TRUE(std::isinf(star.bestCost()));
}

TEST_F(QMPStarTest, ItsFirstPathIsQmpsAndItsLaterOnesAreShorter) {
  // QMP* plans as QMP until its first path: the same seed gives the same
  // first path, in both modes, on the gap problem and the hypercube.
  for (const std::string mode : {"default", "paper"}) {
    for (int problemIndex = 0; problemIndex < 2; ++problemIndex) {
      for (unsigned seed : {1u, 2u, 3u}) {
        SCOPED_TRACE(mode + " problem " + std::to_string(problemIndex) + " seed " +
                     std::to_string(seed));
        const bool gap = problemIndex == 0;
        const std::function<bool(const ob::State*)> valid =
            gap ? std::function<bool(const ob::State*)>(gapValid)
                : [](const ob::State* s) { return hypercubeValid(s, 4); };
        std::vector<std::vector<double>> paths[2];
        std::size_t reports = 0;
        for (int star = 0; star < 2; ++star) {
          auto levels = gap ? gapLevels() : hypercube(4);
          std::unique_ptr<QMP> planner = star == 1
                                             ? std::make_unique<qmp::planners::QMPstar>(levels)
                                             : std::make_unique<QMP>(levels);
          planner->setSeed(seed);
          ASSERT_TRUE(planner->params().setParam("mode", mode));
          certifyWith(*planner, levels.back(), valid);
          auto pdef = gap ? problem(levels.back(), {0.1, 0.1}, {0.9, 0.9})
                          : problem(levels.back(), ones(4, 0.0), ones(4, 1.0));
          const auto& space = levels.back()->getStateSpace();
          auto& path = paths[star];
          pdef->setIntermediateSolutionCallback(
              [&](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost) {
                if (reports++ > 0) return;
                for (const ob::State* state : states) {
                  path.emplace_back();
                  space->copyToReals(path.back(), state);
                }
              });
          planner->setProblemDefinition(pdef);
          planner->setup();
          ASSERT_EQ(solveWithin(*planner, star == 1 ? 60000 : kBudget6),
                    ob::PlannerStatus::EXACT_SOLUTION);
          if (star == 1) continue;
          const auto* first = pdef->getSolutionPath()->as<og::PathGeometric>();
          for (std::size_t i = 0; i < first->getStateCount(); ++i) {
            path.emplace_back();
            space->copyToReals(path.back(), first->getState(i));
          }
        }
        EXPECT_EQ(paths[1], paths[0]);
        EXPECT_GE(reports, 2u) << "QMP* found no shorter path";
      }
    }
  }
}

TEST_F(QMPStarTest, GrowsOnAfterItsFirstPathAndItsCostNeverRises) {
  // A run with more termination checks repeats the shorter one and goes
  // on: its best path is never longer, every level has grown, and over
  // the whole budget the path approaches the optimum (these seeds: within
  // 0.4 %, from first paths after 100 to 300 checks that are 16 to 36 %
  // longer).
  for (const std::string mode : {"default", "paper"}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(mode + " seed " + std::to_string(seed));
      std::vector<StarRun> runs;
      for (unsigned checks : {2000u, 8000u, 32000u, 128000u}) {
        runs.push_back(runGap(seed, checks, mode));
        ASSERT_EQ(runs.back().status, ob::PlannerStatus::EXACT_SOLUTION) << checks << " checks";
        if (runs.size() < 2) continue;
        const StarRun& before = runs[runs.size() - 2];
        EXPECT_LE(runs.back().cost, before.cost + 1e-12) << checks << " checks";
        for (std::size_t k = 0; k < before.vertices.size(); ++k)
          EXPECT_GT(runs.back().vertices[k], before.vertices[k]) << "level " << k + 1;
      }
      EXPECT_LT(runs.back().cost, runs.front().cost);
      EXPECT_LT(runs.back().cost, 1.01 * kGapOptimum);
      // Not below it by more than the 1 mm re-check could let a path clip.
      EXPECT_GT(runs.back().cost, kGapOptimum - 0.005);
    }
  }
}

namespace {

/// QMP* on the gap problem with a counting termination condition.
struct CountedGap {
  std::vector<ob::SpaceInformationPtr> levels = gapLevels();
  qmp::planners::QMPstar planner{levels};
  ob::ProblemDefinitionPtr pdef = problem(levels.back(), {0.1, 0.1}, {0.9, 0.9});
  unsigned checks{0};

  explicit CountedGap(unsigned seed) {
    planner.setSeed(seed);
    certifyWith(planner, levels.back(), gapValid);
  }
  ob::PlannerStatus solve(unsigned budget) {
    planner.setProblemDefinition(pdef);
    planner.setup();
    const unsigned until = checks + budget;
    return planner.solve(
        ob::PlannerTerminationCondition([this, until] { return ++checks > until; }));
  }
  const og::PathGeometric& path() const {
    return *pdef->getSolutionPath()->as<og::PathGeometric>();
  }
};

}  // namespace

TEST_F(QMPStarTest, ReportsEachCheaperPathToTheCallbackAndReturnsTheCheapest) {
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    CountedGap run(seed);
    std::vector<std::pair<unsigned, double>> reports;  // checks, cost
    run.pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner* p, const std::vector<const ob::State*>& states, const ob::Cost c) {
          EXPECT_EQ(p, &run.planner);
          og::PathGeometric path(run.levels.back());
          for (const ob::State* s : states) path.append(s);
          EXPECT_NEAR(path.length(), c.value(), 1e-9);
          reports.emplace_back(run.checks, c.value());
        });
    ASSERT_EQ(run.solve(32000), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_GE(reports.size(), 2u);
    for (std::size_t i = 1; i < reports.size(); ++i)
      EXPECT_LT(reports[i].second, reports[i - 1].second) << "report " << i;
    EXPECT_LT(reports.front().first, 2000u) << "the first path";
    // Every report is a solution; the best comes first.
    EXPECT_EQ(run.pdef->getSolutionCount(), reports.size());
    EXPECT_NEAR(run.path().length(), reports.back().second, 1e-9);
    EXPECT_NEAR(run.planner.bestCost(), reports.back().second, 1e-9);
    expectValidPath(run.path(), run.levels.back(), gapValid);
  }
}

TEST_F(QMPStarTest, CertifiesItsFirstPathToTheEndAndCanStopLaterOnes) {
  // A certifier that stops whenever it may (as at the termination
  // condition): the first path is certified without a stop, as by QMP; the
  // shorter ones are stopped and left out, and the first stays the best.
  CountedGap run(1);
  std::vector<std::pair<bool, int>> calls;  // a stop given, the result
  run.planner.setPathCertifier(
      [&](const og::PathGeometric& path, const std::function<bool()>& stop) {
        const int result = stop ? qmp::planners::kCertificationStopped
                                : firstInvalidSegment(path, run.levels.back(), gapValid);
        calls.emplace_back(static_cast<bool>(stop), result);
        return result;
      });
  ASSERT_EQ(run.solve(32000), ob::PlannerStatus::EXACT_SOLUTION);
  std::size_t first = 0;
  while (first < calls.size() && calls[first].second != -1) ++first;
  ASSERT_LT(first, calls.size()) << "no path was certified";
  ASSERT_GT(calls.size(), first + 1) << "no shorter path was offered";
  for (std::size_t i = 0; i < calls.size(); ++i)
    EXPECT_EQ(calls[i].first, i > first) << "certification " << i;
  EXPECT_EQ(run.pdef->getSolutionCount(), 1u);
  EXPECT_NEAR(run.planner.bestCost(), run.path().length(), 1e-12);
}

TEST_F(QMPStarTest, ASecondSolveGoesOnFromTheFirst) {
  CountedGap run(4);
  ASSERT_EQ(run.solve(2000), ob::PlannerStatus::EXACT_SOLUTION);
  const double first = run.path().length();
  const std::size_t vertices = run.planner.levelStats().back().vertices;
  ASSERT_EQ(run.solve(30000), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_LT(run.path().length(), first);
  EXPECT_GT(run.planner.levelStats().back().vertices, vertices);
  // The same query: the first path is still among the solutions.
  EXPECT_GE(run.pdef->getSolutionCount(), 2u);
}

TEST_F(QMPStarTest, StopsOnceTheBestPathMeetsTheObjectivesCostThreshold) {
  CountedGap run(1);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(run.levels.back());
  objective->setCostThreshold(ob::Cost(1.2));
  run.pdef->setOptimizationObjective(objective);
  ASSERT_EQ(run.solve(1000000), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_LT(run.path().length(), 1.2);
  EXPECT_LT(run.checks, 100000u) << "it ran on after the threshold was met";
  EXPECT_TRUE(run.pdef->hasOptimizedSolution());
}

namespace {

/// Path length, and five times it in the band 0.52 < y < 0.8 left of
/// x = 0.6, as a state cost integral of OMPL (trapezoids per motion).
class BandCost : public ob::StateCostIntegralObjective {
 public:
  explicit BandCost(const ob::SpaceInformationPtr& si) : ob::StateCostIntegralObjective(si) {}
  ob::Cost stateCost(const ob::State* s) const override {
    const bool band = coord(s, 1) > 0.52 && coord(s, 1) < 0.8 && coord(s, 0) < 0.6;
    return ob::Cost(band ? 5.0 : 1.0);
  }
};

}  // namespace

TEST_F(QMPStarTest, RanksPathsByAGivenObjective) {
  // The shortest path crosses the band diagonally; under the band's cost
  // the cheaper one goes right along its lower edge first. Same seed,
  // same budget: the path planned for the objective costs less under it
  // than the path planned for length.
  double cost[2];
  for (int withObjective = 0; withObjective < 2; ++withObjective) {
    CountedGap run(2);
    auto band = std::make_shared<BandCost>(run.levels.back());
    if (withObjective == 1) run.pdef->setOptimizationObjective(band);
    ASSERT_EQ(run.solve(64000), ob::PlannerStatus::EXACT_SOLUTION);
    cost[withObjective] = run.path().cost(band).value();
    if (withObjective == 1) {
      EXPECT_NEAR(run.planner.bestCost(), cost[1], 1e-9);
    }
    expectValidPath(run.path(), run.levels.back(), gapValid);
  }
  EXPECT_LT(cost[1], 0.9 * cost[0]) << "objective " << cost[1] << ", length " << cost[0];
}

TEST_F(QMPStarTest, ShortensTheHypercubesPathWithValidPaths) {
  // Three levels: after the first path the full robot's level grows on
  // and its path gets shorter. (Its lower levels grow too, by the density
  // queue, but slowly: level 1 of this seed, 30 vertices, gets its next
  // turn only after about a million termination checks.)
  auto levels = hypercube(4);
  qmp::planners::QMPstar planner(levels);
  planner.setSeed(3);
  const auto valid = [](const ob::State* s) { return hypercubeValid(s, 4); };
  certifyWith(planner, levels.back(), valid);
  auto pdef = problem(levels.back(), ones(4, 0.0), ones(4, 1.0));
  planner.setProblemDefinition(pdef);
  planner.setup();
  ASSERT_EQ(solveWithin(planner, 5000), ob::PlannerStatus::EXACT_SOLUTION);
  const double first = pdef->getSolutionPath()->length();
  const auto before = planner.levelStats();
  ASSERT_EQ(solveWithin(planner, 200000), ob::PlannerStatus::EXACT_SOLUTION);
  const auto after = planner.levelStats();
  EXPECT_GT(after.back().vertices, before.back().vertices);
  EXPECT_GT(after[1].vertices, before[1].vertices);
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  EXPECT_LT(path->length(), first);
  expectValidPath(*path, levels.back(), valid);
}
