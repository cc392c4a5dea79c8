// Quotient maps onto a BodyPointSpace: SE3 -> R3 and SE2 -> R2 project
// the body point x + R p, and lift back by x = y - R p.
#include <array>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/spaces/owned_state.h"
#include "qmp/spaces/quotient_space.h"
#include "qmp/spaces/sampling.h"

namespace ob = ompl::base;
using qmp::spaces::BodyPointSpace;
using qmp::spaces::OwnedState;
using qmp::spaces::QuotientSpace;
using Real = ob::RealVectorStateSpace::StateType;

namespace {

template <class Space>
std::shared_ptr<Space> bounded(std::shared_ptr<Space> s, unsigned n) {
  ob::RealVectorBounds b(n);
  b.setLow(-10);
  b.setHigh(10);
  s->setBounds(b);
  return s;
}

}  // namespace

TEST(BodyPoint, SE3ToR3ProjectsTheBodyPointByHand) {
  auto se3 = bounded(std::make_shared<ob::SE3StateSpace>(), 3);
  auto r3 = bounded(std::make_shared<BodyPointSpace>(3, std::array<double, 3>{1.0, 2.0, 3.0}), 3);
  const QuotientSpace q(se3, r3);
  EXPECT_NE(q.describe().find("body point"), std::string::npos) << q.describe();
  OwnedState x(se3), p(r3);
  auto* s = x.get()->as<ob::SE3StateSpace::StateType>();
  s->setXYZ(0.5, -1.0, 2.0);
  // A quarter turn about z: R (1, 2, 3) = (-2, 1, 3).
  s->rotation().setAxisAngle(0, 0, 1, M_PI / 2);
  q.project(x.get(), p.get());
  const double* v = p.get()->as<Real>()->values;
  EXPECT_NEAR(v[0], 0.5 - 2.0, 1e-12);
  EXPECT_NEAR(v[1], -1.0 + 1.0, 1e-12);
  EXPECT_NEAR(v[2], 2.0 + 3.0, 1e-12);
}

TEST(BodyPoint, SE3ToR3LiftInvertsProjectOnRandomStates) {
  auto se3 = bounded(std::make_shared<ob::SE3StateSpace>(), 3);
  auto r3 = bounded(std::make_shared<BodyPointSpace>(3, std::array<double, 3>{0.3, -0.7, 1.1}), 3);
  const QuotientSpace q(se3, r3);
  ompl::RNG rng(3);
  OwnedState x(se3), back(se3), p(r3), c(q.fibre());
  for (int i = 0; i < 100; ++i) {
    qmp::spaces::sampleUniform(*se3, rng, x.get());
    q.project(x.get(), p.get());
    q.projectFibre(x.get(), c.get());
    q.lift(p.get(), c.get(), back.get());
    EXPECT_LT(se3->distance(x.get(), back.get()), 1e-9);
  }
}

TEST(BodyPoint, SE2ToR2ProjectsAndLiftsTheBodyPoint) {
  auto se2 = bounded(std::make_shared<ob::SE2StateSpace>(), 2);
  auto r2 = bounded(std::make_shared<BodyPointSpace>(2, std::array<double, 3>{2.0, 0.0, 0.0}), 2);
  const QuotientSpace q(se2, r2);
  OwnedState x(se2), back(se2), p(r2), c(q.fibre());
  auto* s = x.get()->as<ob::SE2StateSpace::StateType>();
  s->setXY(1.0, 1.0);
  s->setYaw(M_PI / 2);  // (2, 0) turns to (0, 2)
  q.project(x.get(), p.get());
  EXPECT_NEAR(p.get()->as<Real>()->values[0], 1.0, 1e-12);
  EXPECT_NEAR(p.get()->as<Real>()->values[1], 3.0, 1e-12);
  q.projectFibre(x.get(), c.get());
  q.lift(p.get(), c.get(), back.get());
  EXPECT_LT(se2->distance(x.get(), back.get()), 1e-12);
}

TEST(BodyPoint, APlainRealBaseKeepsTheOrigin) {
  auto se3 = bounded(std::make_shared<ob::SE3StateSpace>(), 3);
  auto r3 = bounded(std::make_shared<ob::RealVectorStateSpace>(3), 3);
  const QuotientSpace q(se3, r3);
  OwnedState x(se3), p(r3);
  auto* s = x.get()->as<ob::SE3StateSpace::StateType>();
  s->setXYZ(0.5, -1.0, 2.0);
  s->rotation().setAxisAngle(1, 0, 0, 1.0);
  q.project(x.get(), p.get());
  EXPECT_EQ(p.get()->as<Real>()->values[2], 2.0);
}
