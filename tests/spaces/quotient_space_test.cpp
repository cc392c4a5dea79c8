#include "qmp/spaces/quotient_space.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <new>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/error.h"
#include "qmp/spaces/owned_state.h"
#include "qmp/spaces/sampling.h"

// Counts heap allocations so that the hot-loop test can check there are none.
// Sanitizers bring their own operator new, so the count is only kept without them.
#if defined(__SANITIZE_ADDRESS__)
#define QMP_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define QMP_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef QMP_COUNT_ALLOCATIONS
#define QMP_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> gAllocations{0};
}  // namespace

#if QMP_COUNT_ALLOCATIONS
[[gnu::noinline]] void* operator new(std::size_t size) {
  ++gAllocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Out of line, so that GCC does not see free() meet operator new and warn.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace qmp::spaces {
namespace {

namespace ob = ompl::base;

// Coordinate i gets its own bounds, so a fibre that took the wrong bounds shows.
std::shared_ptr<ob::RealVectorStateSpace> realSpace(unsigned n) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned i = 0; i < n; ++i) {
    bounds.setLow(i, -1.0 - i);
    bounds.setHigh(i, 1.0 + 2.0 * i);
  }
  space->setBounds(bounds);
  return space;
}

ob::StateSpacePtr se2() {
  auto space = std::make_shared<ob::SE2StateSpace>();
  space->setBounds(realSpace(2)->getBounds());
  return space;
}

ob::StateSpacePtr se3() {
  auto space = std::make_shared<ob::SE3StateSpace>();
  space->setBounds(realSpace(3)->getBounds());
  return space;
}

ob::StateSpacePtr withReal(const ob::StateSpacePtr& rigid, unsigned n) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(rigid, 1.0);
  space->addSubspace(realSpace(n), 1.0);
  return space;
}

ob::StateSpacePtr so2Power(unsigned n) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (unsigned i = 0; i < n; ++i) space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  return space;
}

struct PairCase {
  std::string name;
  std::function<ob::StateSpacePtr()> bundle;
  std::function<ob::StateSpacePtr()> base;  // returns nullptr for the first level
  QuotientKind kind;
};

void PrintTo(const PairCase& pair, std::ostream* os) { *os << pair.name; }

std::vector<PairCase> supportedPairs() {
  auto none = []() -> ob::StateSpacePtr { return nullptr; };
  return {
      {"FirstLevelSE3xR2", [] { return withReal(se3(), 2); }, none, QuotientKind::First},
      {"FirstLevelR3", [] { return realSpace(3); }, none, QuotientKind::First},
      {"IdentityR3", [] { return realSpace(3); }, [] { return realSpace(3); },
       QuotientKind::Identity},
      {"IdentitySE3xR2", [] { return withReal(se3(), 2); }, [] { return withReal(se3(), 2); },
       QuotientKind::Identity},
      {"IdentitySO2pow2", [] { return so2Power(2); }, [] { return so2Power(2); },
       QuotientKind::Identity},
      {"SE3toR3", se3, [] { return realSpace(3); }, QuotientKind::SE3_R3},
      {"SE2toR2", se2, [] { return realSpace(2); }, QuotientKind::SE2_R2},
      {"R5toR3", [] { return realSpace(5); }, [] { return realSpace(3); }, QuotientKind::Rn_Rm},
      {"R4toR1", [] { return realSpace(4); }, [] { return realSpace(1); }, QuotientKind::Rn_Rm},
      {"SE3xR4toSE3", [] { return withReal(se3(), 4); }, se3, QuotientKind::SE3Rn_SE3},
      {"SE3xR4toSE3xR1", [] { return withReal(se3(), 4); }, [] { return withReal(se3(), 1); },
       QuotientKind::SE3Rn_SE3Rm},
      {"SE3xR4toR3", [] { return withReal(se3(), 4); }, [] { return realSpace(3); },
       QuotientKind::SE3Rn_R3},
      {"SE2xR3toSE2", [] { return withReal(se2(), 3); }, se2, QuotientKind::SE2Rn_SE2},
      {"SE2xR3toSE2xR2", [] { return withReal(se2(), 3); }, [] { return withReal(se2(), 2); },
       QuotientKind::SE2Rn_SE2Rm},
      {"SE2xR3toR2", [] { return withReal(se2(), 3); }, [] { return realSpace(2); },
       QuotientKind::SE2Rn_R2},
      {"SO2pow4toSO2pow2", [] { return so2Power(4); }, [] { return so2Power(2); },
       QuotientKind::SO2n_SO2m},
      {"SO2pow3toPlainSO2", [] { return so2Power(3); },
       [] { return std::make_shared<ob::SO2StateSpace>(); }, QuotientKind::SO2n_SO2m},
      {"SO2pow2toSO2pow1", [] { return so2Power(2); }, [] { return so2Power(1); },
       QuotientKind::SO2n_SO2m},
      {"PlainSO2toSO2pow1", [] { return std::make_shared<ob::SO2StateSpace>(); },
       [] { return so2Power(1); }, QuotientKind::SO2n_SO2m},
  };
}

class EverySupportedPair : public ::testing::TestWithParam<PairCase> {
 protected:
  void SetUp() override {
    bundle_ = GetParam().bundle();
    base_ = GetParam().base();
    quotient_ = std::make_unique<QuotientSpace>(bundle_, base_);
  }
  ob::StateSpacePtr bundle_, base_;
  std::unique_ptr<QuotientSpace> quotient_;
};

TEST_P(EverySupportedPair, IsRecognisedAsTheExpectedKind) {
  EXPECT_EQ(quotient_->kind(), GetParam().kind) << quotient_->describe();
  EXPECT_EQ(quotient_->hasBase(), base_ != nullptr);
}

TEST_P(EverySupportedPair, SplitsTheBundleDimensionIntoBaseAndFibre) {
  const unsigned baseDim = base_ ? base_->getDimension() : 0;
  EXPECT_EQ(quotient_->fibreDimension(), quotient_->fibre()->getDimension());
  EXPECT_EQ(baseDim + quotient_->fibreDimension(), bundle_->getDimension())
      << quotient_->describe();
}

TEST_P(EverySupportedPair, ProjectionsOfALiftGiveBackBaseAndFibre) {
  ompl::RNG rng(7);
  const auto& fibre = quotient_->fibre();
  OwnedState q(bundle_), c(fibre), c2(fibre);
  OwnedState p, p2;
  if (base_) {
    p = OwnedState(base_);
    p2 = OwnedState(base_);
  }
  for (int trial = 0; trial < 50; ++trial) {
    if (base_) sampleUniform(*base_, rng, p.get());
    sampleUniform(*fibre, rng, c.get());
    sampleUniform(*bundle_, rng, q.get());  // lift must overwrite all of q
    quotient_->lift(p.get(), c.get(), q.get());
    sampleUniform(*fibre, rng, c2.get());
    quotient_->projectFibre(q.get(), c2.get());
    EXPECT_TRUE(fibre->equalStates(c.get(), c2.get())) << "trial " << trial;
    if (base_) {
      sampleUniform(*base_, rng, p2.get());
      quotient_->project(q.get(), p2.get());
      EXPECT_TRUE(base_->equalStates(p.get(), p2.get())) << "trial " << trial;
    }
  }
}

TEST_P(EverySupportedPair, LiftOfTheProjectionsGivesBackTheBundleState) {
  ompl::RNG rng(11);
  const auto& fibre = quotient_->fibre();
  OwnedState q(bundle_), q2(bundle_), c(fibre);
  OwnedState p;
  if (base_) p = OwnedState(base_);
  for (int trial = 0; trial < 50; ++trial) {
    sampleUniform(*bundle_, rng, q.get());
    if (base_) quotient_->project(q.get(), p.get());
    quotient_->projectFibre(q.get(), c.get());
    sampleUniform(*bundle_, rng, q2.get());
    quotient_->lift(p.get(), c.get(), q2.get());
    EXPECT_TRUE(bundle_->equalStates(q.get(), q2.get())) << "trial " << trial;
  }
}

TEST_P(EverySupportedPair, RunsItsHotLoopFunctionsWithoutAllocating) {
#if !QMP_COUNT_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is off under sanitizers";
#endif
  ompl::RNG rng(3);
  const auto& fibre = quotient_->fibre();
  OwnedState q(bundle_), c(fibre), p;
  if (base_) p = OwnedState(base_);
  const long before = gAllocations.load();
  for (int trial = 0; trial < 20; ++trial) {
    sampleUniform(*bundle_, rng, q.get());
    perturbInBall(*bundle_, rng, 0.1, q.get());
    if (base_) quotient_->project(q.get(), p.get());
    quotient_->projectFibre(q.get(), c.get());
    quotient_->lift(p.get(), c.get(), q.get());
  }
  EXPECT_EQ(gAllocations.load() - before, 0);
}

INSTANTIATE_TEST_SUITE_P(QuotientSpace, EverySupportedPair, ::testing::ValuesIn(supportedPairs()),
                         [](const ::testing::TestParamInfo<PairCase>& info) {
                           return info.param.name;
                         });

TEST(QuotientSpace, RealVectorFibreOfUnitBoxHasMeasureOne) {
  auto bundle = std::make_shared<ob::RealVectorStateSpace>(5);
  bundle->setBounds(0.0, 1.0);
  auto base = std::make_shared<ob::RealVectorStateSpace>(3);
  base->setBounds(0.0, 1.0);
  const QuotientSpace quotient(bundle, base);
  EXPECT_EQ(quotient.fibreDimension(), 2u);
  EXPECT_DOUBLE_EQ(quotient.fibreMeasure(), 1.0);
}

TEST(QuotientSpace, SO2FibreHasMeasureTwoPi) {
  const QuotientSpace quotient(se2(), realSpace(2));
  EXPECT_DOUBLE_EQ(quotient.fibreMeasure(), 2.0 * M_PI);
}

TEST(QuotientSpace, SO3FibreHasOmplsMeasurePiSquared) {
  const QuotientSpace quotient(se3(), realSpace(3));
  EXPECT_DOUBLE_EQ(quotient.fibreMeasure(), M_PI * M_PI);
}

TEST(QuotientSpace, CompoundFibreMeasureIsTheProductOfItsComponents) {
  // realSpace(2) is [-1, 1] x [-2, 3].
  const QuotientSpace quotient(withReal(se3(), 2), realSpace(3));
  EXPECT_DOUBLE_EQ(quotient.fibreMeasure(), M_PI * M_PI * 2.0 * 5.0);
  const QuotientSpace angles(so2Power(3), so2Power(1));
  EXPECT_DOUBLE_EQ(angles.fibreMeasure(), 4.0 * M_PI * M_PI);
}

TEST(QuotientSpace, FirstLevelFibreMeasureIgnoresCompoundWeights) {
  // OMPL weighs SE2's rotation by 0.5 in getMeasure; a volume must not.
  auto bundle = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds square(2);
  square.setLow(0.0);
  square.setHigh(2.0);
  bundle->setBounds(square);
  const QuotientSpace quotient(bundle, nullptr);
  EXPECT_DOUBLE_EQ(quotient.fibreMeasure(), 4.0 * 2.0 * M_PI);
  EXPECT_EQ(quotient.fibre(), quotient.bundle());
}

TEST(QuotientSpace, EmptyFibreHasMeasureOne) {
  const QuotientSpace quotient(se3(), se3());
  EXPECT_EQ(quotient.fibreDimension(), 0u);
  EXPECT_DOUBLE_EQ(quotient.fibreMeasure(), 1.0);
}

TEST(QuotientSpace, RealFibreTakesTheBoundsOfTheDroppedBundleCoordinates) {
  const auto bundleBounds = realSpace(5)->getBounds();
  const QuotientSpace quotient(realSpace(5), realSpace(3));
  const auto& fibreBounds = quotient.fibre()->as<ob::RealVectorStateSpace>()->getBounds();
  ASSERT_EQ(fibreBounds.low.size(), 2u);
  for (unsigned i = 0; i < 2; ++i) {
    EXPECT_EQ(fibreBounds.low[i], bundleBounds.low[3 + i]);
    EXPECT_EQ(fibreBounds.high[i], bundleBounds.high[3 + i]);
  }
}

TEST(QuotientSpace, CompoundFibreTakesTheBoundsOfTheBundlesRealPart) {
  const auto realBounds = realSpace(4)->getBounds();
  const QuotientSpace partial(withReal(se3(), 4), withReal(se3(), 1));
  const auto& partialBounds = partial.fibre()->as<ob::RealVectorStateSpace>()->getBounds();
  ASSERT_EQ(partialBounds.low.size(), 3u);
  EXPECT_EQ(partialBounds.low[0], realBounds.low[1]);
  EXPECT_EQ(partialBounds.high[2], realBounds.high[3]);

  const QuotientSpace toPosition(withReal(se3(), 4), realSpace(3));
  const auto* fibre = toPosition.fibre()->as<ob::CompoundStateSpace>();
  ASSERT_EQ(fibre->getSubspaceCount(), 2u);
  EXPECT_EQ(fibre->getSubspace(0)->getType(), ob::STATE_SPACE_SO3);
  const auto& bounds = fibre->getSubspace(1)->as<ob::RealVectorStateSpace>()->getBounds();
  EXPECT_EQ(bounds.low, realBounds.low);
  EXPECT_EQ(bounds.high, realBounds.high);
}

void expectUnsupported(const ob::StateSpacePtr& bundle, const ob::StateSpacePtr& base) {
  const std::string bundleName = describeSpace(*bundle), baseName = describeSpace(*base);
  try {
    QuotientSpace quotient(bundle, base);
    ADD_FAILURE() << bundleName << " -> " << baseName << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(bundleName + " -> " + baseName), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(QuotientSpace, RejectsUnsupportedPairsNamingBothSpaces) {
  expectUnsupported(realSpace(3), realSpace(5));
  expectUnsupported(se3(), realSpace(2));
  expectUnsupported(withReal(se3(), 4), se2());
  expectUnsupported(so2Power(2), realSpace(1));
  expectUnsupported(withReal(se3(), 2), withReal(se3(), 4));
  expectUnsupported(se2(), realSpace(3));
  expectUnsupported(so2Power(2), so2Power(3));
  expectUnsupported(std::make_shared<ob::SO3StateSpace>(), realSpace(3));
}

TEST(QuotientSpace, UnsupportedPairMessageReadsLikeTheExample) {
  try {
    QuotientSpace quotient(withReal(se3(), 4), realSpace(5));
    FAIL() << "SE3xR4 -> R5 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("unsupported quotient: SE3xR4 -> R5 (levels must nest", 0), 0u)
        << e.what();
  }
}

TEST(QuotientSpace, ProjectOnTheFirstLevelIsALogicError) {
  const QuotientSpace quotient(realSpace(2), nullptr);
  OwnedState q(quotient.bundle()), p(quotient.bundle());
  EXPECT_THROW(quotient.project(q.get(), p.get()), std::logic_error);
}

TEST(DescribeSpace, NamesBasicSpaces) {
  EXPECT_EQ(describeSpace(*realSpace(3)), "R3");
  EXPECT_EQ(describeSpace(*se2()), "SE2");
  EXPECT_EQ(describeSpace(*se3()), "SE3");
  EXPECT_EQ(describeSpace(ob::SO2StateSpace()), "SO2");
  EXPECT_EQ(describeSpace(ob::SO3StateSpace()), "SO3");
}

TEST(DescribeSpace, NamesCompoundSpaces) {
  EXPECT_EQ(describeSpace(*so2Power(3)), "SO2^3");
  EXPECT_EQ(describeSpace(*withReal(se3(), 4)), "SE3xR4");
  EXPECT_EQ(describeSpace(*withReal(se2(), 2)), "SE2xR2");
  auto other = std::make_shared<ob::CompoundStateSpace>();
  other->addSubspace(realSpace(2), 1.0);
  other->addSubspace(std::make_shared<ob::SO3StateSpace>(), 1.0);
  other->addSubspace(so2Power(2), 1.0);
  EXPECT_EQ(describeSpace(*other), "R2xSO3xSO2^2");
}

TEST(QuotientSpace, DescribeNamesBundleBaseAndFibre) {
  EXPECT_EQ(QuotientSpace(withReal(se3(), 4), se3()).describe(), "SE3xR4 -> SE3 (fibre R4)");
  EXPECT_EQ(QuotientSpace(withReal(se3(), 4), realSpace(3)).describe(),
            "SE3xR4 -> R3 (fibre SO3xR4)");
  EXPECT_EQ(QuotientSpace(realSpace(3), realSpace(3)).describe(), "R3 -> R3 (fibre empty)");
  EXPECT_EQ(QuotientSpace(se2(), nullptr).describe(), "SE2 (first level, fibre SE2)");
}

}  // namespace
}  // namespace qmp::spaces
