#include "qmp/collision/rigid_body.h"

#include <cmath>

#include <gtest/gtest.h>

#include "qmp/error.h"

namespace {

using qmp::collision::Primitive;
using qmp::collision::RigidBodyScene;

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

TEST(RigidBodyScene, ABoxTouchesAWallOnlyWhereTheyOverlap) {
  // A 1.5 x 0.2 x 0.2 bar and a wall at x in [-0.2, 0].
  const RigidBodyScene scene({Primitive::box({1.5, 0.2, 0.2}, {0, 0, 0})},
                             {Primitive::boxBetween({-0.2, -5, -5}, {0, 5, 5})});
  EXPECT_FALSE(scene.collides(at(0.8, 0, 0)));
  EXPECT_TRUE(scene.collides(at(0.7, 0, 0)));
  EXPECT_TRUE(scene.collides(at(-0.1, 0, 0)));
  EXPECT_FALSE(scene.collides(at(-0.1, 5.2, 0)));  // beside the wall
  // Turned a quarter about z, the bar is 0.2 long in x.
  Eigen::Isometry3d turned = at(0.15, 0, 0);
  turned.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_FALSE(scene.collides(turned));
  EXPECT_NEAR(scene.bodyRadius(), 0.5 * std::sqrt(1.5 * 1.5 + 0.08), 1e-12);
}

TEST(RigidBodyScene, SpheresAndOffsetPartsFollowTheBodyPose) {
  const RigidBodyScene scene(
      {Primitive::sphere(0.1, {0, 0, 0}), Primitive::box({0.2, 0.2, 0.2}, {0, 0, 1})},
      {Primitive::sphere(0.5, {2, 0, 0})});
  EXPECT_FALSE(scene.collides(at(1.35, 0, 0)));
  EXPECT_TRUE(scene.collides(at(1.45, 0, 0)));
  EXPECT_TRUE(scene.collides(at(2.0, 0, -1.0)));  // the offset box reaches the sphere
  EXPECT_NEAR(scene.bodyRadius(), std::sqrt(0.01 + 0.01 + 1.1 * 1.1), 1e-12);
}

TEST(RigidBodyScene, TwoScenesBuiltAlikeAnswerAlikeAndMoveIndependently) {
  RigidBodyScene a({Primitive::box({1, 1, 1}, {0, 0, 0})}, {Primitive::box({1, 1, 1}, {3, 0, 0})});
  RigidBodyScene b = std::move(a);  // the moved-to scene keeps the geometry
  EXPECT_TRUE(b.collides(at(2.2, 0, 0)));
  EXPECT_FALSE(b.collides(at(1.8, 0, 0)));
}

TEST(RigidBodyScene, RejectsDegeneratePrimitives) {
  EXPECT_THROW(RigidBodyScene({Primitive::box({0, 1, 1}, {0, 0, 0})}, {}), qmp::InputError);
  EXPECT_THROW(RigidBodyScene({Primitive::sphere(0.0, {0, 0, 0})}, {}), qmp::InputError);
}

}  // namespace
