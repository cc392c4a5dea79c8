// The hypercube's exact segment check against a fine sampled one, its
// motion validator and certificate, and QMP on larger hypercubes. Every loop
// is bounded by a count of segments, samples or termination checks.
#include "../../src/problem/hypercube_corridor.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/planners/qmp.h"
#include "qmp/problem/builtin.h"
#include "qmp/problem/planner_factory.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using qmp::problem::detail::checkCorridorSegment;
using qmp::problem::detail::CorridorSegment;
using qmp::problem::detail::inHypercubeCorridor;

constexpr double kW = 0.1;
/// About ten times the termination checks QMP used on hypercube-60 (seeds
/// 1 to 3: 2984, 2690, 2994).
constexpr unsigned kQmpChecks = 30000;
using Point = std::vector<double>;

/// a + t (b - a), as OMPL's RealVectorStateSpace::interpolate computes it.
Point along(const Point& a, const Point& b, double t) {
  Point p(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) p[i] = a[i] + (b[i] - a[i]) * t;
  return p;
}

bool isFree(const Point& p) {
  return inHypercubeCorridor(p.data(), static_cast<unsigned>(p.size()), kW);
}

/// A point of box k (k < 0: a point of no box in particular, in or near the
/// cube), sometimes on a face of the box or just outside the cube.
Point pointNear(ompl::RNG& rng, unsigned n, int k) {
  Point p(n);
  for (unsigned i = 0; i < n; ++i) {
    const int ii = static_cast<int>(i);
    if (k < 0)
      p[i] = rng.uniformReal(-0.05, 1.05);
    else if (ii < k)
      p[i] = rng.uniformReal(1.0 - kW, 1.0);
    else if (ii == k)
      p[i] = rng.uniformReal(0.0, 1.0);
    else
      p[i] = rng.uniformReal(0.0, kW);
    const double pick = rng.uniform01();
    if (pick < 0.03) p[i] = pick < 0.015 ? kW : 1.0 - kW;  // on a face
    if (pick > 0.995) p[i] = pick > 0.9975 ? 1.0 : 0.0;
  }
  if (rng.uniform01() < 0.02) p[rng.uniformInt(0, static_cast<int>(n) - 1)] += 0.02;  // may leave
  return p;
}

struct Tally {
  int valid = 0, invalid = 0, gapsBelowSampling = 0;
};

/// One segment: every sample of a valid segment is free; on an invalid one,
/// the samples up to freeUntil are free and points just after it are not.
void expectAgreesWithSampling(const Point& a, const Point& b, int samples, Tally& tally) {
  const auto n = static_cast<unsigned>(a.size());
  const CorridorSegment exact = checkCorridorSegment(a.data(), b.data(), n, kW);
  EXPECT_EQ(exact.freeUntil >= 0.0, isFree(a)) << "the start's verdict is the point test's";
  if (exact.valid) {
    EXPECT_TRUE(isFree(b)) << "the end's verdict is the point test's";
  }
  int firstBad = -1;
  for (int i = 0; i <= samples && firstBad < 0; ++i)
    if (!isFree(along(a, b, static_cast<double>(i) / samples))) firstBad = i;
  if (exact.valid) {
    ++tally.valid;
    ASSERT_EQ(firstBad, -1) << "a segment called free has a colliding sample";
    EXPECT_EQ(exact.freeUntil, 1.0);
    return;
  }
  ++tally.invalid;
  if (exact.freeUntil < 0.0) return;  // the start itself (checked above)
  // Samples up to freeUntil (less rounding) are free...
  if (firstBad >= 0) {
    EXPECT_GE(static_cast<double>(firstBad) / samples, exact.freeUntil - 1e-9);
  } else {
    ++tally.gapsBelowSampling;  // the blocked stretch lies between two samples
  }
  // ...and the segment collides right after it.
  bool blocked = false;
  for (double dt : {1e-10, 1e-8, 1e-6})
    blocked = blocked || !isFree(along(a, b, std::min(1.0, exact.freeUntil + dt)));
  EXPECT_TRUE(blocked) << "freeUntil " << exact.freeUntil << " is not where the segment collides";
}

TEST(HypercubeSegment, AgreesWithAFineSampledCheckOnRandomSegments) {
  ompl::RNG rng(7);
  for (unsigned n : {2u, 3u, 5u, 12u, 40u}) {
    Tally tally;
    for (int s = 0; s < 1500 && !::testing::Test::HasFatalFailure(); ++s) {
      const int k = rng.uniformInt(-1, static_cast<int>(n) - 1);
      // Same box, neighbouring boxes, two apart, or anywhere.
      const int kind = rng.uniformInt(0, 3);
      const int kb = kind == 0   ? k
                     : kind == 1 ? std::min<int>(k + 1, n - 1)
                     : kind == 2 ? std::min<int>(k + 2, n - 1)
                                 : rng.uniformInt(-1, static_cast<int>(n) - 1);
      const Point a = pointNear(rng, n, k), b = pointNear(rng, n, kb);
      expectAgreesWithSampling(a, b, 2000, tally);
    }
    // Both verdicts are common, so the check above could fail either way.
    EXPECT_GT(tally.valid, 100) << n;
    EXPECT_GT(tally.invalid, 100) << n;
    EXPECT_LT(tally.gapsBelowSampling, 30) << n;
  }
}

TEST(HypercubeSegment, DecidesCornersFacesAndNonFiniteValuesExactly) {
  const auto check = [](const Point& a, const Point& b) {
    return checkCorridorSegment(a.data(), b.data(), static_cast<unsigned>(a.size()), kW);
  };
  EXPECT_TRUE(check({0, 0, 0}, {1, 0, 0}).valid);
  EXPECT_TRUE(check({0.95, 0.05, 0}, {0.95, 1, 0}).valid);     // turns inside the corner box
  EXPECT_FALSE(check({0.5, 0, 0}, {1, 0.5, 0}).valid);         // cuts the corner
  EXPECT_TRUE(check({0.9, 0, 0}, {0.9, 1, 0}).valid);          // along the face x0 = 1 - w
  EXPECT_FALSE(check({0.89, 0, 0}, {0.89, 1, 0}).valid);       // just outside it
  EXPECT_TRUE(check({0.1, 0.1, 0.1}, {0.0, 0.1, 0.0}).valid);  // the start box's faces
  EXPECT_FALSE(check({1, 0, 0}, {1, 0, 1}).valid);             // skips axis 1
  EXPECT_FALSE(check({0, 0, 0}, {1.2, 0, 0}).valid);           // leaves the cube
  EXPECT_NEAR(check({0, 0, 0}, {1.2, 0, 0}).freeUntil, 1.0 / 1.2, 1e-12);
  const CorridorSegment corner = check({0.5, 0, 0}, {1, 0.5, 0});
  EXPECT_NEAR(corner.freeUntil, 0.2, 1e-12);  // x1 = 0.1 at t = 0.2, while x0 < 0.9
  const double nan = std::nan("");
  EXPECT_FALSE(check({0, 0, 0}, {nan, 0, 0}).valid);
  EXPECT_FALSE(check({0, 0, 0}, {0, INFINITY, 0}).valid);
  EXPECT_FALSE(check({nan, 0, 0}, {0, 0, 0}).valid);
}

/// The problem's validator: the same verdicts, and a blocked motion's last
/// valid state is free, reachable, and on the 0.01 grid before freeUntil.
TEST(HypercubeSegment, TheLevelsValidatorReportsAFreeLastValidState) {
  const qmp::problem::Problem p = qmp::problem::makeBuiltin("builtin:hypercube-6");
  const auto& si = p.full();
  ompl::RNG rng(11);
  ob::ScopedState<> s1(si->getStateSpace()), s2(si->getStateSpace()), last(si->getStateSpace());
  int blocked = 0;
  for (int s = 0; s < 2000; ++s) {
    const int k = rng.uniformInt(0, 5);
    Point a = pointNear(rng, 6, k), b = pointNear(rng, 6, std::min(k + rng.uniformInt(0, 2), 5));
    if (!isFree(a)) continue;
    si->getStateSpace()->copyFromReals(s1.get(), a);
    si->getStateSpace()->copyFromReals(s2.get(), b);
    const CorridorSegment exact = checkCorridorSegment(a.data(), b.data(), 6, kW);
    EXPECT_EQ(si->isValid(s1.get()), true);
    EXPECT_EQ(si->checkMotion(s1.get(), s2.get()), exact.valid);
    std::pair<ob::State*, double> lv{last.get(), -1.0};
    ASSERT_EQ(si->checkMotion(s1.get(), s2.get(), lv), exact.valid);
    if (exact.valid) continue;
    ++blocked;
    EXPECT_GE(lv.second, 0.0);
    EXPECT_LE(lv.second, exact.freeUntil + 1e-12);
    const double steps = std::max(1.0, std::ceil(si->distance(s1.get(), s2.get()) / 0.01));
    EXPECT_GT(lv.second, exact.freeUntil - 1.0 / steps - 1e-12);
    EXPECT_TRUE(si->isValid(last.get()));
    EXPECT_TRUE(si->checkMotion(s1.get(), last.get()));
  }
  EXPECT_GT(blocked, 200);
}

TEST(HypercubeCertificate, IsExactAndNamesTheSegmentThatCutsACorner) {
  const qmp::problem::Problem p = qmp::problem::makeBuiltin("builtin:hypercube-3");
  og::PathGeometric path(p.full());
  ob::ScopedState<> s(p.full()->getStateSpace());
  for (const Point& w : std::vector<Point>{{0, 0, 0}, {0.95, 0, 0}, {0.95, 0.95, 0}, {1, 1, 1}}) {
    p.full()->getStateSpace()->copyFromReals(s.get(), w);
    path.append(s.get());
  }
  const auto ok = p.certify(path);
  EXPECT_TRUE(ok.valid) << ok.reason;
  EXPECT_EQ(ok.resolution, 0.0);  // exact
  // Segment 1 cuts the corner at axis 1 over 0.5 % of its length (0.5 mm),
  // between two samples of a 1 mm certificate; the exact one sees it.
  og::PathGeometric cut(p.full());
  for (const Point& w :
       std::vector<Point>{{0, 0, 0}, {0.8995, 0, 0}, {0.9, 0.1005, 0}, {0.9, 1, 0}}) {
    p.full()->getStateSpace()->copyFromReals(s.get(), w);
    cut.append(s.get());
  }
  const auto bad = p.certify(cut);
  EXPECT_FALSE(bad.valid);
  EXPECT_EQ(bad.segment, 1) << bad.reason;
  EXPECT_NE(bad.reason.find("segment 1 "), std::string::npos) << bad.reason;
  EXPECT_TRUE(p.certify(path, [] { return true; }).stopped);
}

/// QMP on `problem` with `seed` and parameter overrides, solved within
/// kQmpChecks termination checks.
struct QmpRun {
  ob::PlannerPtr planner;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerStatus status;
};

QmpRun solveWithinChecks(const qmp::problem::Problem& problem, unsigned seed,
                         std::map<std::string, std::string> params) {
  qmp::problem::PlannerOptions options;
  options.seed = seed;
  options.params = std::move(params);
  QmpRun run;
  run.planner = qmp::problem::makePlanner("qmp", problem, options);
  run.pdef = std::make_shared<ob::ProblemDefinition>(problem.full());
  run.pdef->setStartAndGoalStates(problem.startState(), problem.goalState());
  run.planner->setProblemDefinition(run.pdef);
  run.planner->setup();
  ob::IterationTerminationCondition checks(kQmpChecks);
  run.status = run.planner->solve(checks);
  return run;
}

/// QMP on hypercubes up to 60-D: 3 seeds each within a count of
/// termination checks; every path passes the exact certificate.
TEST(HypercubeQmp, SolvesLargerHypercubesWithExactlyCertifiedPaths) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  for (const std::string name : {"builtin:hypercube-20", "builtin:hypercube-60"}) {
    const auto problem = qmp::problem::makeBuiltin(name);
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const QmpRun run = solveWithinChecks(problem, seed, {});
      ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << name << " " << seed;
      const auto cert = problem.certify(*run.pdef->getSolutionPath()->as<og::PathGeometric>());
      EXPECT_TRUE(cert.valid) << name << " seed " << seed << ": " << cert.reason;
    }
  }
}

/// The lift tries first the fibre order that lifted the level below: on the
/// hypercube "fibre last" lifts every level, so from level 3 on each level
/// needs one lift; without the rule each level first fails "fibre first".
TEST(HypercubeQmp, EachLevelLiftsFirstInTheOrderThatLiftedTheLevelBelow) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto problem = qmp::problem::makeBuiltin("builtin:hypercube-12");
  for (const std::string rule : {"1", "0"}) {
    const QmpRun run = solveWithinChecks(problem, 3, {{"lift_order_from_below", rule}});
    ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << rule;
    const auto cert = problem.certify(*run.pdef->getSolutionPath()->as<og::PathGeometric>());
    EXPECT_TRUE(cert.valid) << cert.reason;
    const auto stats = run.planner->as<qmp::planners::QMP>()->levelStats();
    ASSERT_EQ(stats.size(), 11u);
    EXPECT_EQ(stats[1].lifts, 2u) << "level 2 has no order to follow: fibre first, then last";
    for (std::size_t k = 1; k < stats.size(); ++k) {
      EXPECT_EQ(stats[k].liftsConnected, 1u) << "level " << k + 1;
      EXPECT_EQ(stats[k].liftOrder, 1) << "level " << k + 1;
      if (k >= 2) {
        EXPECT_EQ(stats[k].lifts, rule == "1" ? 1u : 2u) << "level " << k + 1;
      }
    }
  }
}

/// On the two levels R^2 < R^30 only the fourth lift order (fibre last, one
/// coordinate at a time) follows the corridor: orders 0 to 2 fail first.
/// Without it (lift_fibre_axes=0) no lift connects.
TEST(HypercubeQmp, TheAxisOrderLiftsAPlanarPathIntoThirtyDimensions) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto problem = qmp::problem::makeBuiltin("builtin:hypercube-30-step-28");
  for (const std::string axes : {"1", "0"}) {
    const QmpRun run = solveWithinChecks(problem, 2, {{"lift_fibre_axes", axes}});
    const auto stats = run.planner->as<qmp::planners::QMP>()->levelStats();
    ASSERT_EQ(stats.size(), 2u);
    ASSERT_GE(stats[1].lowerPaths, 1u) << "level 1 found no path within the checks";
    if (axes == "1") {
      ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION);
      const auto cert = problem.certify(*run.pdef->getSolutionPath()->as<og::PathGeometric>());
      EXPECT_TRUE(cert.valid) << cert.reason;
      EXPECT_EQ(stats[1].lifts, 4u);
      EXPECT_EQ(stats[1].liftOrder, 3);
    } else {
      EXPECT_EQ(stats[1].liftsConnected, 0u);
      EXPECT_EQ(stats[1].lifts % 3, 0u) << "three orders per lower path";
    }
  }
}

}  // namespace
