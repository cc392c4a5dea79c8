#include "qmp/collision/motion_validator.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/error.h"

namespace {

namespace ob = ompl::base;
using qmp::collision::DisplacementMotionValidator;

constexpr double kWallMin = 50.0;
constexpr double kWallMax = 50.01;  // a 1 cm wall across a 100 m square

double x(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values[0]; }

ob::SpaceInformationPtr pointInWalledSquare() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 100.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [](const ob::State* s) { return x(s) < kWallMin || x(s) > kWallMax; });
  return si;
}

std::shared_ptr<DisplacementMotionValidator> validatorFor(const ob::SpaceInformationPtr& si,
                                                          double resolution) {
  // The bound holds the space, not `si`: si owns the validator, so holding
  // si would make a reference cycle.
  auto euclidean = [space = si->getStateSpace()](const ob::State* a, const ob::State* b) {
    return space->distance(a, b);
  };
  auto mv = std::make_shared<DisplacementMotionValidator>(si, euclidean, resolution);
  si->setMotionValidator(mv);
  si->setup();
  return mv;
}

void setPoint(ob::ScopedState<>& s, double px, double py) {
  s[0] = px;
  s[1] = py;
}

TEST(DisplacementMotionValidator, NeverPassesThroughAThinWallWhileTheFractionRuleDoes) {
  auto si = pointInWalledSquare();
  auto mv = validatorFor(si, 0.005);

  auto ompl_si = pointInWalledSquare();
  ompl_si->setStateValidityCheckingResolution(0.01);  // 1 % of the space's extent
  ompl_si->setup();
  auto fraction = std::make_shared<ob::DiscreteMotionValidator>(ompl_si);

  ompl::RNG rng(7);
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  int fractionPassed = 0;
  for (int i = 0; i < 500; ++i) {
    setPoint(a, rng.uniformReal(40.0, 49.99), rng.uniformReal(0.0, 100.0));
    setPoint(b, rng.uniformReal(50.02, 60.0), rng.uniformReal(0.0, 100.0));
    EXPECT_FALSE(mv->checkMotion(a.get(), b.get())) << "motion " << i;
    EXPECT_FALSE(mv->checkMotion(b.get(), a.get())) << "reverse motion " << i;
    if (fraction->checkMotion(a.get(), b.get())) ++fractionPassed;
  }
  EXPECT_GT(fractionPassed, 400) << "the comparison is meant to show the fraction rule failing";
  EXPECT_EQ(mv->getInvalidMotionCount(), 1000u);
  EXPECT_EQ(mv->getValidMotionCount(), 0u);
}

TEST(DisplacementMotionValidator, LastValidStateLiesJustBeforeTheWall) {
  auto si = pointInWalledSquare();
  auto mv = validatorFor(si, 0.005);
  ompl::RNG rng(11);
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace()), last(si->getStateSpace());
  for (int i = 0; i < 200; ++i) {
    setPoint(a, rng.uniformReal(40.0, 49.99), rng.uniformReal(0.0, 100.0));
    setPoint(b, rng.uniformReal(50.02, 60.0), rng.uniformReal(0.0, 100.0));
    std::pair<ob::State*, double> lastValid{last.get(), -1.0};
    ASSERT_FALSE(mv->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_LT(x(last.get()), kWallMin);
    // The next checked state is at most one resolution further on.
    EXPECT_GT(x(last.get()), kWallMin - 0.005 - 1e-9);
    EXPECT_GE(lastValid.second, 0.0);
    EXPECT_LT(lastValid.second, 1.0);
    const double expectedX = x(a.get()) + lastValid.second * (x(b.get()) - x(a.get()));
    EXPECT_NEAR(x(last.get()), expectedX, 1e-9);
  }
}

TEST(DisplacementMotionValidator, LastValidIsTheStartWhenTheFirstStepHitsAndTheEndIsReported) {
  auto si = pointInWalledSquare();
  auto mv = validatorFor(si, 1.0);
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  setPoint(a, 49.9, 5.0);
  setPoint(b, 50.005, 5.0);  // end state inside the wall, one step away
  std::pair<ob::State*, double> lastValid{nullptr, -1.0};
  EXPECT_FALSE(mv->checkMotion(a.get(), b.get(), lastValid));
  EXPECT_DOUBLE_EQ(lastValid.second, 0.0);
}

TEST(DisplacementMotionValidator, AcceptsMotionsThatStayOnOneSideAndCountsThem) {
  auto si = pointInWalledSquare();
  auto mv = validatorFor(si, 0.005);
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  setPoint(a, 10.0, 10.0);
  setPoint(b, 49.99, 90.0);
  EXPECT_TRUE(mv->checkMotion(a.get(), b.get()));
  std::pair<ob::State*, double> lastValid{nullptr, -1.0};
  EXPECT_TRUE(mv->checkMotion(a.get(), b.get(), lastValid));
  EXPECT_DOUBLE_EQ(lastValid.second, -1.0) << "lastValid must be untouched on success";
  EXPECT_EQ(mv->getValidMotionCount(), 2u);
  EXPECT_TRUE(si->checkMotion(a.get(), b.get())) << "SpaceInformation uses the validator";
}

TEST(DisplacementMotionValidator, StepsAreTheBoundOverTheResolutionRoundedUpAndAtLeastOne) {
  auto si = pointInWalledSquare();
  auto mv = validatorFor(si, 0.25);
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  setPoint(a, 1.0, 1.0);
  setPoint(b, 1.0, 1.0);
  EXPECT_EQ(mv->steps(a.get(), b.get()), 1u);
  setPoint(b, 2.0, 1.0);
  EXPECT_EQ(mv->steps(a.get(), b.get()), 4u);
  setPoint(b, 2.1, 1.0);
  EXPECT_EQ(mv->steps(a.get(), b.get()), 5u);
  EXPECT_DOUBLE_EQ(mv->resolution(), 0.25);
}

TEST(DisplacementMotionValidator, RejectsANonPositiveResolution) {
  auto si = pointInWalledSquare();
  auto bound = [](const ob::State*, const ob::State*) { return 1.0; };
  EXPECT_THROW(DisplacementMotionValidator(si, bound, 0.0), qmp::InputError);
  EXPECT_THROW(DisplacementMotionValidator(si, bound, -1.0), qmp::InputError);
  EXPECT_THROW(DisplacementMotionValidator(si, nullptr, 1.0), qmp::InputError);
}

}  // namespace

namespace {

/// A 100 m square with no obstacle whose checker counts its calls.
ob::SpaceInformationPtr countingSquare(std::shared_ptr<std::size_t> calls) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 100.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([calls](const ob::State*) {
    ++*calls;
    return true;
  });
  return si;
}

}  // namespace

TEST(DisplacementMotionValidator, AMotionOverTheCapIsRefusedWithoutCheckingIt) {
  auto calls = std::make_shared<std::size_t>(0);
  auto si = countingSquare(calls);
  auto mv = validatorFor(si, 1e-9);  // 100 m would need 1e11 steps
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  setPoint(a, 0.0, 0.0);
  setPoint(b, 100.0, 0.0);
  EXPECT_EQ(mv->steps(a.get(), b.get()), DisplacementMotionValidator::kMaxChecksPerMotion + 1);
  EXPECT_FALSE(mv->checkMotion(a.get(), b.get()));
  EXPECT_EQ(*calls, 0u);
  EXPECT_EQ(mv->getInvalidMotionCount(), 1u);
}

TEST(DisplacementMotionValidator, TheLastValidFormChecksTheFirstStepsUpToTheCap) {
  auto calls = std::make_shared<std::size_t>(0);
  auto si = countingSquare(calls);
  const double resolution = 1e-5;  // 100 m: 1e7 steps, ten times the cap
  auto mv = validatorFor(si, resolution);
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace()), last(si->getStateSpace());
  setPoint(a, 0.0, 0.0);
  setPoint(b, 100.0, 0.0);
  std::pair<ob::State*, double> lastValid{last.get(), -1.0};
  EXPECT_FALSE(mv->checkMotion(a.get(), b.get(), lastValid));
  const double cap = DisplacementMotionValidator::kMaxChecksPerMotion;
  EXPECT_EQ(*calls, DisplacementMotionValidator::kMaxChecksPerMotion);
  EXPECT_NEAR(lastValid.second, cap / 1e7, 1e-12);
  EXPECT_NEAR(x(last.get()), cap * resolution, 1e-6) << "one resolution apart, from the start";
}

TEST(DisplacementMotionValidator, AnInfiniteStepCountLeavesTheStartAsTheLastValidState) {
  auto calls = std::make_shared<std::size_t>(0);
  auto si = countingSquare(calls);
  auto huge = [](const ob::State*, const ob::State*) { return 1e300; };
  auto mv = std::make_shared<DisplacementMotionValidator>(si, huge, 1e-300);
  si->setMotionValidator(mv);
  si->setup();
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  setPoint(a, 1.0, 1.0);
  setPoint(b, 2.0, 1.0);
  std::pair<ob::State*, double> lastValid{nullptr, -1.0};
  EXPECT_FALSE(mv->checkMotion(a.get(), b.get(), lastValid));
  EXPECT_EQ(lastValid.second, 0.0);
  EXPECT_EQ(*calls, 0u);
}
