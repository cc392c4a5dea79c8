#include "qmp/spaces/sampling.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/spaces/DiscreteStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>

#include "qmp/error.h"
#include "qmp/spaces/owned_state.h"

namespace qmp::spaces {
namespace {

namespace ob = ompl::base;
using RealState = ob::RealVectorStateSpace::StateType;
using SE3State = ob::SE3StateSpace::StateType;

std::shared_ptr<ob::RealVectorStateSpace> realSpace(unsigned n, double low, double high) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  space->setBounds(low, high);
  return space;
}

ob::RealVectorBounds box(unsigned n, double low, double high) {
  ob::RealVectorBounds bounds(n);
  bounds.setLow(low);
  bounds.setHigh(high);
  return bounds;
}

std::shared_ptr<ob::SE3StateSpace> se3(double low, double high) {
  auto space = std::make_shared<ob::SE3StateSpace>();
  space->setBounds(box(3, low, high));
  return space;
}

ob::StateSpacePtr se3xR(unsigned n) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se3(-5.0, 5.0), 1.0);
  space->addSubspace(realSpace(n, -2.0, 3.0), 1.0);
  return space;
}

double quaternionNorm(const ob::SO3StateSpace::StateType& q) {
  return std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
}

double squaredDistance(const double* a, const double* b, unsigned n) {
  double d = 0.0;
  for (unsigned i = 0; i < n; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

TEST(SampleUniform, StaysWithinRealVectorBounds) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds bounds(4);
  for (unsigned i = 0; i < 4; ++i) {
    bounds.setLow(i, -1.0 * i);
    bounds.setHigh(i, 0.5 + i);
  }
  space->setBounds(bounds);
  ompl::RNG rng(1);
  OwnedState x(space);
  for (int k = 0; k < 1000; ++k) {
    sampleUniform(*space, rng, x.get());
    for (unsigned i = 0; i < 4; ++i) {
      EXPECT_GE(x.as<RealState>()->values[i], bounds.low[i]);
      EXPECT_LT(x.as<RealState>()->values[i], bounds.high[i]);
    }
  }
}

TEST(SampleUniform, GivesSE3PositionsInBoundsAndUnitQuaternions) {
  auto space = se3(-2.0, 1.0);
  ompl::RNG rng(2);
  OwnedState x(space);
  for (int k = 0; k < 1000; ++k) {
    sampleUniform(*space, rng, x.get());
    EXPECT_TRUE(space->satisfiesBounds(x.get()));
    EXPECT_NEAR(quaternionNorm(x.as<SE3State>()->rotation()), 1.0, 1e-9);
  }
}

TEST(SampleUniform, GivesSE2YawInMinusPiToPi) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  space->setBounds(box(2, 0.0, 1.0));
  ompl::RNG rng(3);
  OwnedState x(space);
  for (int k = 0; k < 1000; ++k) {
    sampleUniform(*space, rng, x.get());
    const double yaw = x.as<ob::SE2StateSpace::StateType>()->getYaw();
    EXPECT_GE(yaw, -M_PI);
    EXPECT_LT(yaw, M_PI);
    EXPECT_TRUE(space->satisfiesBounds(x.get()));
  }
}

TEST(SampleUniform, SpreadsSamplesEvenlyOverTheBounds) {
  auto line = realSpace(1, 0.0, 1.0);
  ob::SO2StateSpace circle;
  ompl::RNG rng(4);
  OwnedState x(line), a(circle);
  const int count = 4000;
  double sum = 0.0;
  int lowQuarterOfCircle = 0;
  for (int k = 0; k < count; ++k) {
    sampleUniform(*line, rng, x.get());
    sum += x.as<RealState>()->values[0];
    sampleUniform(circle, rng, a.get());
    if (a.as<ob::SO2StateSpace::StateType>()->value < -M_PI / 2) ++lowQuarterOfCircle;
  }
  EXPECT_NEAR(sum / count, 0.5, 0.03);
  EXPECT_NEAR(static_cast<double>(lowQuarterOfCircle) / count, 0.25, 0.03);
}

TEST(SampleUniform, RepeatsTheSameSamplesForTheSameSeed) {
  const auto space = se3xR(3);
  ompl::RNG first(42), second(42), other(43);
  OwnedState a(space), b(space), c(space);
  bool otherSeedDiffers = false;
  for (int k = 0; k < 20; ++k) {
    sampleUniform(*space, first, a.get());
    sampleUniform(*space, second, b.get());
    sampleUniform(*space, other, c.get());
    EXPECT_TRUE(space->equalStates(a.get(), b.get())) << "sample " << k;
    otherSeedDiffers = otherSeedDiffers || !space->equalStates(a.get(), c.get());
  }
  EXPECT_TRUE(otherSeedDiffers);
}

TEST(SampleUniform, RejectsUnsupportedSpaces) {
  ompl::RNG rng(5);
  ob::TimeStateSpace time;
  OwnedState t(time);
  EXPECT_THROW(sampleUniform(time, rng, t.get()), InputError);

  auto mixed = std::make_shared<ob::CompoundStateSpace>();
  mixed->addSubspace(realSpace(2, 0.0, 1.0), 1.0);
  mixed->addSubspace(std::make_shared<ob::DiscreteStateSpace>(0, 3), 1.0);
  OwnedState m(mixed);
  try {
    sampleUniform(*mixed, rng, m.get());
    FAIL() << "a discrete component was sampled";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Discrete"), std::string::npos) << e.what();
  }
}

TEST(PerturbInBall, MovesARealVectorStateByAtMostTheRadius) {
  auto space = realSpace(5, -10.0, 10.0);
  ompl::RNG rng(6);
  OwnedState center(space), x(space);
  for (unsigned i = 0; i < 5; ++i) center.as<RealState>()->values[i] = 0.1 * i;
  const double radius = 0.7;
  double largest = 0.0;
  for (int k = 0; k < 500; ++k) {
    space->copyState(x.get(), center.get());
    perturbInBall(*space, rng, radius, x.get());
    const double d =
        std::sqrt(squaredDistance(x.as<RealState>()->values, center.as<RealState>()->values, 5));
    EXPECT_LE(d, radius + 1e-12);
    largest = std::max(largest, d);
  }
  EXPECT_GT(largest, 0.9 * radius);
}

TEST(PerturbInBall, IsUniformInThePlaneDisc) {
  // Uniform in a disc: a quarter of the offsets fall within half the radius.
  auto space = realSpace(2, -10.0, 10.0);
  ompl::RNG rng(7);
  OwnedState x(space);
  const int count = 4000;
  int inner = 0;
  for (int k = 0; k < count; ++k) {
    x.as<RealState>()->values[0] = 0.0;
    x.as<RealState>()->values[1] = 0.0;
    perturbInBall(*space, rng, 1.0, x.get());
    const double* v = x.as<RealState>()->values;
    if (v[0] * v[0] + v[1] * v[1] < 0.25) ++inner;
  }
  EXPECT_NEAR(static_cast<double>(inner) / count, 0.25, 0.03);
}

TEST(PerturbInBall, PutsHighDimensionalOffsetsNearTheSphere) {
  // In 100 dimensions almost all of a ball's volume lies near its surface.
  auto space = realSpace(100, -10.0, 10.0);
  ompl::RNG rng(8);
  OwnedState zero(space), x(space);
  for (unsigned i = 0; i < 100; ++i) zero.as<RealState>()->values[i] = 0.0;
  double sum = 0.0;
  const int count = 200;
  for (int k = 0; k < count; ++k) {
    space->copyState(x.get(), zero.get());
    perturbInBall(*space, rng, 1.0, x.get());
    const double d =
        std::sqrt(squaredDistance(x.as<RealState>()->values, zero.as<RealState>()->values, 100));
    EXPECT_LE(d, 1.0 + 1e-12);
    sum += d;
  }
  EXPECT_GT(sum / count, 0.97);
}

TEST(PerturbInBall, StaysInBoundsNearACorner) {
  auto space = realSpace(3, 0.0, 1.0);
  ompl::RNG rng(9);
  OwnedState x(space);
  for (int k = 0; k < 500; ++k) {
    for (unsigned i = 0; i < 3; ++i) x.as<RealState>()->values[i] = 0.99;
    perturbInBall(*space, rng, 0.5, x.get());
    EXPECT_TRUE(space->satisfiesBounds(x.get()));
  }
}

TEST(PerturbInBall, MovesTranslationAndJointsAsOneBallAndRotatesByAtMostTheRadius) {
  const auto space = se3xR(2);
  const auto* compound = space->as<ob::CompoundStateSpace>();
  const auto& so3 = *compound->getSubspace(0)->as<ob::SE3StateSpace>()->getSubspace(1);
  ompl::RNG rng(10);
  OwnedState start(space), x(space);
  const double radius = 0.4;
  for (int k = 0; k < 500; ++k) {
    sampleUniform(*space, rng, start.get());
    // Keep away from the bounds so that clamping does not shorten the offset.
    auto* pose = start.as<ob::CompoundState>()->as<SE3State>(0);
    pose->setXYZ(0.0, 1.0, -1.0);
    double* joints = start.as<ob::CompoundState>()->as<RealState>(1)->values;
    joints[0] = 0.5;
    joints[1] = 0.0;
    space->copyState(x.get(), start.get());
    perturbInBall(*space, rng, radius, x.get());

    const auto* moved = x.as<ob::CompoundState>()->as<SE3State>(0);
    const double* movedJoints = x.as<ob::CompoundState>()->as<RealState>(1)->values;
    const double dx = moved->getX() - pose->getX(), dy = moved->getY() - pose->getY(),
                 dz = moved->getZ() - pose->getZ();
    const double realOffset = dx * dx + dy * dy + dz * dz + squaredDistance(movedJoints, joints, 2);
    EXPECT_LE(std::sqrt(realOffset), radius + 1e-12);
    EXPECT_NEAR(quaternionNorm(moved->rotation()), 1.0, 1e-9);
    // OMPL's SO3 distance is half the rotation angle.
    EXPECT_LE(so3.distance(&moved->rotation(), &pose->rotation()), radius / 2 + 1e-9);
  }
}

TEST(PerturbInBall, TurnsAnSO2AngleByAtMostTheRadius) {
  ob::SO2StateSpace circle;
  ompl::RNG rng(11);
  OwnedState start(circle), x(circle);
  const double radius = 0.3;
  double largest = 0.0;
  for (int k = 0; k < 500; ++k) {
    sampleUniform(circle, rng, start.get());
    circle.copyState(x.get(), start.get());
    perturbInBall(circle, rng, radius, x.get());
    EXPECT_TRUE(circle.satisfiesBounds(x.get()));
    const double d = circle.distance(x.get(), start.get());
    EXPECT_LE(d, radius + 1e-12);
    largest = std::max(largest, d);
  }
  EXPECT_GT(largest, 0.9 * radius);
}

TEST(PerturbInBall, RepeatsTheSameOffsetsForTheSameSeed) {
  const auto space = se3xR(3);
  ompl::RNG start(1), first(12), second(12);
  OwnedState a(space), b(space);
  sampleUniform(*space, start, a.get());
  space->copyState(b.get(), a.get());
  for (int k = 0; k < 20; ++k) {
    perturbInBall(*space, first, 0.2, a.get());
    perturbInBall(*space, second, 0.2, b.get());
    EXPECT_TRUE(space->equalStates(a.get(), b.get())) << "step " << k;
  }
}

// The Gaussians of the direction are kept on the stack up to 64 coordinates
// and replayed from a copy of the RNG beyond: either way the RNG draws one
// uniform and n Gaussians, and the point moves by at most the radius.
TEST(PerturbInBall, DrawsOneUniformAndNGaussiansOnEitherSideOf64Coordinates) {
  for (unsigned n : {1u, 63u, 64u, 65u, 150u}) {
    const auto space = realSpace(n, -10.0, 10.0);
    ompl::RNG rng(17), reference(17);
    OwnedState x(space), start(space);
    for (unsigned i = 0; i < n; ++i) start.as<RealState>()->values[i] = 0.5;
    space->copyState(x.get(), start.get());
    perturbInBall(*space, rng, 0.3, x.get());
    EXPECT_LE(space->distance(x.get(), start.get()), 0.3 + 1e-12) << n;
    EXPECT_GT(space->distance(x.get(), start.get()), 0.0) << n;
    // The offset is scale * g_i with the reference's Gaussians.
    const double u = reference.uniform01();
    std::vector<double> g(n);
    double norm = 0.0;
    for (unsigned i = 0; i < n; ++i) {
      g[i] = reference.gaussian01();
      norm += g[i] * g[i];
    }
    const double scale = 0.3 * std::pow(u, 1.0 / n) / std::sqrt(norm);
    for (unsigned i = 0; i < n; ++i)
      EXPECT_DOUBLE_EQ(x.as<RealState>()->values[i], 0.5 + scale * g[i]) << n << " " << i;
    EXPECT_EQ(rng.uniform01(), reference.uniform01()) << "the RNGs drifted apart at n = " << n;
  }
}

TEST(PerturbInBall, RejectsUnsupportedSpacesWithoutTouchingTheState) {
  auto mixed = std::make_shared<ob::CompoundStateSpace>();
  mixed->addSubspace(realSpace(2, 0.0, 1.0), 1.0);
  mixed->addSubspace(std::make_shared<ob::TimeStateSpace>(), 1.0);
  ompl::RNG rng(13);
  OwnedState x(mixed), copy(mixed);
  double* v = x.as<ob::CompoundState>()->as<RealState>(0)->values;
  v[0] = 0.25;
  v[1] = 0.75;
  x.as<ob::CompoundState>()->as<ob::TimeStateSpace::StateType>(1)->position = 0.0;
  mixed->copyState(copy.get(), x.get());
  EXPECT_THROW(perturbInBall(*mixed, rng, 0.1, x.get()), InputError);
  EXPECT_TRUE(mixed->equalStates(x.get(), copy.get()));
}

}  // namespace
}  // namespace qmp::spaces
