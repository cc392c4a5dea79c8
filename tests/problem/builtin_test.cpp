#include "qmp/problem/builtin.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/error.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using qmp::problem::BuiltinOptions;
using qmp::problem::Level;
using qmp::problem::makeBuiltin;
using qmp::problem::Problem;

const bool kSeeded = [] {
  ompl::RNG::setSeed(20180901);
  return true;
}();

const double kPi = std::acos(-1.0);

const std::vector<std::string> kFixedNames = {"builtin:planar-arm", "builtin:nonsimple",
                                              "builtin:spurious", "builtin:double-l"};

std::size_t valueCount(const ob::SpaceInformationPtr& si) {
  return si->getStateSpace()->getValueLocations().size();
}

/// Every built-in level keeps the first coordinates of the full robot:
/// hypercube R^N -> R^k, SE2 -> R2 (x, y), SE3 -> R3 (position), SO2xSO2 -> SO2.
std::vector<double> projectByHand(const Level& level, const std::vector<double>& full) {
  return {full.begin(), full.begin() + static_cast<long>(valueCount(level.si))};
}

bool validOn(const Level& level, const std::vector<double>& reals) {
  ob::ScopedState<> s(level.si->getStateSpace());
  level.si->getStateSpace()->copyFromReals(s.get(), reals);
  return level.si->isValid(s.get());
}

bool validFull(const Problem& p, const std::vector<double>& reals) {
  return validOn(p.levels.back(), reals);
}

og::PathGeometric pathThrough(const Problem& p, const std::vector<std::vector<double>>& waypoints) {
  og::PathGeometric path(p.full());
  ob::ScopedState<> s(p.full()->getStateSpace());
  for (const auto& w : waypoints) {
    p.full()->getStateSpace()->copyFromReals(s.get(), w);
    path.append(s.get());
  }
  return path;
}

std::vector<double> reals(const Problem& p, const ob::State* s) {
  std::vector<double> out;
  p.full()->getStateSpace()->copyToReals(out, s);
  return out;
}

TEST(BuiltinNames, ListTheFiveProblemsAndRecogniseThePrefix) {
  EXPECT_EQ(qmp::problem::builtinNames().size(), 5u);
  EXPECT_TRUE(qmp::problem::isBuiltinName("builtin:spurious"));
  EXPECT_TRUE(qmp::problem::isBuiltinName("builtin:whatever"));
  EXPECT_FALSE(qmp::problem::isBuiltinName("problems/double-l.yaml"));
}

TEST(MakeBuiltin, RejectsHypercubesOutsideThreeToThreeHundredAndUnknownNames) {
  for (const std::string name : {"builtin:hypercube-2", "builtin:hypercube-301",
                                 "builtin:hypercube-", "builtin:hypercube-x7"}) {
    try {
      makeBuiltin(name);
      ADD_FAILURE() << name << " did not throw";
    } catch (const qmp::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find("[3, 300]"), std::string::npos) << what;
    }
  }
  EXPECT_THROW(makeBuiltin("builtin:nope"), qmp::InputError);
  EXPECT_THROW(makeBuiltin("builtin:nonsimple", BuiltinOptions{0.0}), qmp::InputError);
  EXPECT_NO_THROW(makeBuiltin("builtin:hypercube-3"));
  EXPECT_NO_THROW(makeBuiltin("builtin:hypercube-100"));
}

// builtin:hypercube-N-step-S: levels R^2 < R^(2+S) < ... < R^N, S in [1, N - 2].
TEST(MakeBuiltin, TheHypercubesLevelStepChoosesTheChainAndIsChecked) {
  const auto dims = [](const Problem& p) {
    std::vector<unsigned> d;
    for (const auto& level : p.levels) d.push_back(level.si->getStateDimension());
    return d;
  };
  EXPECT_EQ(dims(makeBuiltin("builtin:hypercube-10-step-3")), (std::vector<unsigned>{2, 5, 8, 10}));
  EXPECT_EQ(dims(makeBuiltin("builtin:hypercube-10-step-8")), (std::vector<unsigned>{2, 10}));
  EXPECT_EQ(dims(makeBuiltin("builtin:hypercube-5-step-1")),
            dims(makeBuiltin("builtin:hypercube-5")));
  EXPECT_EQ(makeBuiltin("builtin:hypercube-10-step-3").name, "builtin:hypercube-10-step-3");
  EXPECT_EQ(makeBuiltin("builtin:hypercube-10-step-1").name, "builtin:hypercube-10");
  for (const std::string name :
       {"builtin:hypercube-10-step-0", "builtin:hypercube-10-step-9", "builtin:hypercube-10-step-",
        "builtin:hypercube-10-step-x", "builtin:hypercube-3-step-2"}) {
    try {
      makeBuiltin(name);
      ADD_FAILURE() << name << " did not throw";
    } catch (const qmp::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find("level step S"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  EXPECT_THROW(makeBuiltin("builtin:hypercube-301-step-2"), qmp::InputError);
}

TEST(MakeBuiltin, FillsLevelsCoordinatesAndHeuristicDefaults) {
  const Problem cube = makeBuiltin("builtin:hypercube-5");
  ASSERT_EQ(cube.levels.size(), 4u);  // R2, R3, R4, R5
  for (std::size_t i = 0; i < cube.levels.size(); ++i)
    EXPECT_EQ(cube.levels[i].si->getStateDimension(), i + 2);
  EXPECT_EQ(cube.coordinateNames.size(), 5u);
  EXPECT_DOUBLE_EQ(cube.epsilon, 0.01);

  for (const auto& name : kFixedNames) {
    const Problem p = makeBuiltin(name, BuiltinOptions{1.3});
    EXPECT_EQ(p.name, name);
    ASSERT_EQ(p.levels.size(), 2u) << name;
    EXPECT_EQ(p.start.size(), valueCount(p.full())) << name;
    EXPECT_EQ(p.goal.size(), valueCount(p.full())) << name;
    EXPECT_EQ(p.coordinateNames.size(), p.start.size()) << name;
    EXPECT_DOUBLE_EQ(p.delta, 1.3) << name;
    EXPECT_DOUBLE_EQ(p.epsilon, name == "builtin:planar-arm" ? 0.1 : 0.01) << name;
    EXPECT_EQ(p.levelSpaces().size(), 2u);
    EXPECT_TRUE(p.certify) << name;
    for (const auto& level : p.levels) {
      EXPECT_FALSE(level.description.empty()) << name;
      EXPECT_GT(level.resolution, 0.0) << name;
    }
    // delta = 1.3 inflates the disk/sphere level beyond its robot: say so.
    EXPECT_EQ(p.notices.size(), name == "builtin:planar-arm" ? 0u : 1u) << name;
    ob::ScopedState<> start = p.startState();
    EXPECT_EQ(reals(p, start.get()), p.start) << name;
    EXPECT_FALSE(p.full()->equalStates(start.get(), p.goalState().get())) << name;
  }
}

TEST(MakeBuiltin, StartAndGoalAreValidOnEveryLevelWithTheDefaultInflation) {
  std::vector<std::string> names = kFixedNames;
  names.insert(names.end(),
               {"builtin:hypercube-3", "builtin:hypercube-12", "builtin:hypercube-100"});
  for (const auto& name : names) {
    const Problem p = makeBuiltin(name);
    EXPECT_TRUE(p.full()->isValid(p.startState().get())) << name;
    EXPECT_TRUE(p.full()->isValid(p.goalState().get())) << name;
    for (const auto& level : p.levels) {
      EXPECT_TRUE(validOn(level, projectByHand(level, p.start))) << name << " " << level.name;
      EXPECT_TRUE(validOn(level, projectByHand(level, p.goal))) << name << " " << level.name;
    }
  }
}

TEST(MakeBuiltin, KnownCollidingStatesAreInvalid) {
  const Problem cube = makeBuiltin("builtin:hypercube-4");
  for (const auto& level : cube.levels)
    EXPECT_FALSE(validOn(level, std::vector<double>(valueCount(level.si), 0.5))) << level.name;
  EXPECT_FALSE(validFull(cube, {1.0, 0.5, 1.0, 0.0}));  // skipped the corner at axis 1
  EXPECT_FALSE(validFull(cube, {0.0, 0.0, 0.0, 1.2}));  // out of bounds

  const Problem dl = makeBuiltin("builtin:double-l");
  const double h = std::sqrt(0.5);
  EXPECT_FALSE(validFull(dl, {-0.1, -5.0, 0.0, 0, 0, 0, 1}));  // inside the wall, off the hole
  EXPECT_FALSE(validOn(dl.levels[0], {-0.1, -5.0, 0.0}));
  EXPECT_TRUE(validOn(dl.levels[0], {-0.1, 1.0, 0.0}));       // the sphere fits through the hole
  EXPECT_TRUE(validFull(dl, {-0.1, 1.0, 0.0, 0, 0, 0, 1}));   // so does box A, across it
  EXPECT_FALSE(validFull(dl, {-0.1, 0.3, 0.0, 0, 0, 0, 1}));  // A touches the hole's edge
  EXPECT_FALSE(validFull(dl, {-0.1, 1.0, 0.0, 0, 0, h, h}));  // turned, B hits the wall above
  EXPECT_TRUE(validFull(dl, {1.0, 0.0, 0.0, 0, 0, h, h}));    // C reaches through the hole
  EXPECT_FALSE(validFull(dl, {1.0, -3.0, 0.0, 0, 0, h, h}));  // C reaches into the wall
  EXPECT_FALSE(validFull(dl, {9.0, 0.0, 0.0, 0, 0, 0, 1}));   // out of bounds

  const Problem ns = makeBuiltin("builtin:nonsimple");
  EXPECT_FALSE(validFull(ns, {2.5, 0.0, 0.5 * kPi}));  // cannot turn in the corridor
  EXPECT_TRUE(validFull(ns, {6.8, 0.0, 0.5 * kPi}));   // can turn in the room
  EXPECT_FALSE(validFull(ns, {3.0, 0.5, 0.0}));        // inside the ceiling

  const Problem sp = makeBuiltin("builtin:spurious");
  EXPECT_TRUE(validOn(sp.levels[0], {5.0, 0.25}));  // the disk passes below the block
  for (double theta = -kPi; theta < kPi; theta += 0.05)
    EXPECT_FALSE(validFull(sp, {5.0, 0.25, theta})) << theta;  // the L does not
  EXPECT_TRUE(validFull(sp, {5.0, 4.875, 0.0}));               // it passes above

  const Problem arm = makeBuiltin("builtin:planar-arm");
  EXPECT_FALSE(validOn(arm.levels[0], {-0.5 * kPi}));  // link 1 points into the inner obstacle
  EXPECT_FALSE(validFull(arm, {-0.5 * kPi, 1.0}));
  EXPECT_TRUE(validOn(arm.levels[0], {0.0}));
  EXPECT_FALSE(validFull(arm, {0.0, 0.0}));  // stretched into the right obstacle
  EXPECT_TRUE(validFull(arm, {0.0, 3.1}));   // folded, it passes
}

TEST(Certify, AcceptsFreePathsAndNamesTheSegmentThatJumpsThroughAnObstacle) {
  const double h = std::sqrt(0.5);
  struct Case {
    std::string name;
    std::vector<std::vector<double>> free, jump;
    std::string failing;
  };
  const std::vector<Case> cases = {
      {"builtin:hypercube-3",
       {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}},
       {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}},
       "segment 1 "},
      {"builtin:planar-arm",
       {{-1.1, 0.0}, {-1.1, 3.1}, {0.5, 3.1}, {2.0, 3.1}, {-2.7, 3.1}, {-2.04, 3.1}, {-2.04, -0.5}},
       {{-1.1, 0.0}, {-2.04, -0.5}},
       "segment 0 "},
      {"builtin:nonsimple",
       {{2.5, 0, 0}, {6.8, 0, 0}, {6.8, 0, -kPi}, {1.0, 0, -kPi}},
       {{2.5, 0, 0}, {6.8, 0, -kPi}},
       "segment 0 "},
      {"builtin:spurious",
       {{1.5, 1, 0}, {1.5, 4.875, 0}, {8.5, 4.875, 0}, {8.5, 1, 0}, {8.5, 1, 0.5 * kPi}},
       {{1.5, 1, 0}, {8.5, 1, 0}, {8.5, 1, 0.5 * kPi}},
       "segment 0 "},
      {"builtin:double-l",
       {{3, 0, 0, 0, 0, 0, 1}, {3, 2, 1, 0, 0, 0, 1}, {4, 2, 1, 0, 0, h, h}},
       {{3, 0, 0, 0, 0, 0, 1}, {-3, -1, 0.45, 0, 0, h, h}},
       "segment 0 "},
  };
  for (const auto& c : cases) {
    const Problem p = makeBuiltin(c.name);
    const auto ok = p.certify(pathThrough(p, c.free));
    EXPECT_TRUE(ok.valid) << c.name << ": " << ok.reason;
    EXPECT_TRUE(ok.reason.empty()) << c.name;
    EXPECT_GT(ok.checks, c.free.size()) << c.name;
    const auto bad = p.certify(pathThrough(p, c.jump));
    EXPECT_FALSE(bad.valid) << c.name;
    EXPECT_NE(bad.reason.find(c.failing), std::string::npos) << c.name << ": " << bad.reason;
    EXPECT_EQ(bad.segment, c.failing == "segment 1 " ? 1 : 0) << c.name;
  }
  const Problem p = makeBuiltin("builtin:spurious");
  const auto inWall = p.certify(pathThrough(p, {{1.5, 1, 0}, {5.0, 2.0, 0.0}}));
  EXPECT_FALSE(inWall.valid);
  EXPECT_EQ(inWall.segment, 0) << inWall.reason;
  EXPECT_FALSE(p.certify(og::PathGeometric(p.full())).valid);
}

/// Uniform valid states of the full robot, by rejection (or, for the
/// hypercube, whose corridor is too thin for rejection, by construction).
std::vector<std::vector<double>> validSamples(const Problem& p, std::size_t count) {
  std::vector<std::vector<double>> out;
  ompl::RNG rng(42);
  const auto& si = p.full();
  if (p.name.rfind("builtin:hypercube-", 0) == 0) {
    const std::size_t n = p.start.size();
    while (out.size() < count) {
      const auto k = static_cast<std::size_t>(rng.uniformInt(-1, static_cast<int>(n) - 1) + 1);
      std::vector<double> s(n);  // k == 0: no coordinate above w; else s[k-1] is the highest
      for (std::size_t i = 0; i < n; ++i) {
        if (k > 0 && i + 1 < k)
          s[i] = rng.uniformReal(0.9, 1.0);
        else if (k > 0 && i + 1 == k)
          s[i] = rng.uniformReal(0.1001, 1.0);
        else
          s[i] = rng.uniformReal(0.0, 0.1);
      }
      out.push_back(s);
    }
    return out;
  }
  auto sampler = si->allocStateSampler();
  ob::ScopedState<> s(si->getStateSpace());
  for (int tries = 0; out.size() < count && tries < 200000; ++tries) {
    sampler->sampleUniform(s.get());
    if (si->isValid(s.get())) out.push_back(reals(p, s.get()));
  }
  return out;
}

TEST(MakeBuiltin, EveryValidStateProjectsToAValidStateOnEveryLowerLevel) {
  // The paper's necessary condition holds without clearance inflation
  // (delta > 1 trades it for speed), so nesting is checked at delta = 1.
  std::vector<std::string> names = kFixedNames;
  names.insert(names.end(), {"builtin:hypercube-3", "builtin:hypercube-9", "builtin:hypercube-40"});
  for (const auto& name : names) {
    const Problem p = makeBuiltin(name, BuiltinOptions{1.0});
    const auto samples = validSamples(p, 2000);
    ASSERT_EQ(samples.size(), 2000u) << name;
    int failures = 0;
    for (const auto& s : samples) {
      ASSERT_TRUE(validFull(p, s)) << name;
      for (std::size_t k = 0; k + 1 < p.levels.size(); ++k)
        if (!validOn(p.levels[k], projectByHand(p.levels[k], s)) && ++failures <= 3)
          ADD_FAILURE() << name << ": a valid state projects to an invalid one on level "
                        << p.levels[k].name;
    }
    EXPECT_EQ(failures, 0) << name;
  }
}

/// Solves the full problem with a plain OMPL planner on levels.back().si.
template <typename Planner>
std::shared_ptr<ob::ProblemDefinition> solveWith(const Problem& p, double seconds) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(p.full());
  pdef->setStartAndGoalStates(p.startState(), p.goalState());
  Planner planner(p.full());
  planner.setProblemDefinition(pdef);
  planner.setup();
  const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(seconds));
  return status == ob::PlannerStatus::EXACT_SOLUTION ? pdef : nullptr;
}

/// A path planned at the level's resolution may clip an obstacle corner
/// over a stretch shorter than one planning step, which the fine certifier
/// then reports. Anything else (an invalid state, or a segment that fails
/// the planner's own validator) would be a bug in the planner or validators.
void expectCertifiedOrClippedBetweenPlanningChecks(const Problem& p,
                                                   const og::PathGeometric& path) {
  const auto certificate = p.certify(path);
  ::testing::Test::RecordProperty("certified", certificate.valid ? "yes" : certificate.reason);
  if (certificate.valid) return;
  ASSERT_GE(certificate.segment, 0) << certificate.reason;
  const auto i = static_cast<std::size_t>(certificate.segment);
  ASSERT_LT(i + 1, path.getStateCount()) << certificate.reason;
  EXPECT_TRUE(p.full()->isValid(path.getState(i))) << certificate.reason;
  EXPECT_TRUE(p.full()->checkMotion(path.getState(i), path.getState(i + 1))) << certificate.reason;
}

class SolvableWithRRTConnect : public ::testing::TestWithParam<std::string> {};

TEST_P(SolvableWithRRTConnect, WithinThirtySecondsAndAnyCertifierFailureIsAClippedCorner) {
  ASSERT_TRUE(kSeeded);
  const Problem p = makeBuiltin(GetParam());
  const auto solved = solveWith<og::RRTConnect>(p, 30.0);
  ASSERT_TRUE(solved) << GetParam();
  expectCertifiedOrClippedBetweenPlanningChecks(
      p, *solved->getSolutionPath()->as<og::PathGeometric>());
}

INSTANTIATE_TEST_SUITE_P(BuiltinProblems, SolvableWithRRTConnect,
                         ::testing::Values("builtin:planar-arm", "builtin:nonsimple",
                                           "builtin:spurious"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param.substr(8);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// RRTConnect did not solve the double L within 30 s (measured: no solution
// in 120 s for one seed, 114 s for another); plain PRM took 0.6 to 34 s over
// ten seeds, and PRM with OMPL's bridge-test sampler, which puts its samples
// in narrow passages such as the hole, 0.03 to 1.4 s over thirteen.
TEST(BuiltinProblems, TheDoubleLIsSolvableWithPrmWithinSixtySeconds) {
  ASSERT_TRUE(kSeeded);
  const Problem p = makeBuiltin("builtin:double-l");
  p.full()->setValidStateSamplerAllocator([](const ob::SpaceInformation* si) {
    return std::make_shared<ob::BridgeTestValidStateSampler>(si);
  });
  const auto solved = solveWith<og::PRM>(p, 60.0);
  ASSERT_TRUE(solved);
  // About one PRM path in ten clipped a hole edge (measured: over 0.1 % of
  // one segment), so the certificate itself is not required.
  expectCertifiedOrClippedBetweenPlanningChecks(
      p, *solved->getSolutionPath()->as<og::PathGeometric>());
}

}  // namespace
