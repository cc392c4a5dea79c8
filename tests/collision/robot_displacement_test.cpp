#include "qmp/collision/robot_displacement.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "qmp/robot/subset.h"

namespace {

using namespace qmp::collision;
using qmp::collision::test::at;
using qmp::collision::test::ModelBuilder;
using qmp::robot::JointType;
namespace t = qmp::collision::test;

Eigen::Isometry3d turned(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  pose.translation() = p;
  return pose;
}

// A tree with every joint kind: revolute joints about tilted axes, a fixed
// tip carrying a mesh, a prismatic slider, a mimic joint with multiplier -2
// and a continuous wheel; shapes of every kind, some off their link origin.
std::shared_ptr<const qmp::robot::Model> everyJointKind() {
  ModelBuilder b("base", {t::box({0.3, 0.2, 0.1}, at(0.1, 0, 0))});
  b.add("l1", "base", JointType::Revolute, at(0, 0, 0.1), {0, 0, 1},
        {t::cylinder(0.05, 0.4, at(0, 0, 0.2)), t::sphere(0.05, at(0.1, 0, 0.3))});
  b.add("l2", "l1", JointType::Revolute, turned({1, 0, 0}, 0.3, {0, 0, 0.4}), {0, 1, 0},
        {t::box({0.5, 0.06, 0.06}, at(0.25, 0, 0))});
  b.add("tip", "l2", JointType::Fixed, turned({0, 0, 1}, 0.5, {0.5, 0, 0}), {1, 0, 0},
        {t::mesh(t::dataPath("cube.stl"), Eigen::Vector3d::Constant(0.1), at(0.05, 0, 0))});
  b.add("slider", "tip", JointType::Prismatic, at(0.1, 0, 0), {1, 0, 0},
        {t::box({0.1, 0.1, 0.1}, at(0, 0, 0))}, 0.0, 0.2);
  const int wrist = b.add("l5", "slider", JointType::Revolute, at(0.1, 0, 0), {1, 1, 0},
                          {t::box({0.2, 0.04, 0.04}, turned({0, 0, 1}, 0.4, {0.1, 0.05, 0}))});
  const int finger = b.add("finger", "slider", JointType::Revolute, at(0, 0.1, 0), {0, 0, 1},
                           {t::box({0.1, 0.02, 0.02}, at(0.05, 0, 0))});
  b.mimic(finger, wrist, -2.0, 0.1);
  b.add("wheel", "base", JointType::Continuous, at(-0.2, 0, 0), {1, 0, 0},
        {t::cylinder(0.1, 0.05, turned({0, 1, 0}, M_PI / 2, {0, 0, 0}))});
  return b.build();
}

// Points on each shape, in its link's frame: box corners, rims and poles of
// cylinders and spheres, mesh vertices, and random points inside boxes.
std::vector<std::pair<int, Eigen::Vector3d>> samplePoints(const RobotGeometry& geometry,
                                                          std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::pair<int, Eigen::Vector3d>> points;
  for (const LinkShape& s : geometry.shapes()) {
    std::vector<Eigen::Vector3d> local;
    const Eigen::Vector3d& size = s.shape.size;
    switch (s.shape.kind) {
      case qmp::robot::Geometry::Kind::Box:
        for (int i = 0; i < 8; ++i) {
          local.push_back(0.5 * Eigen::Vector3d(i & 1 ? size.x() : -size.x(),
                                                i & 2 ? size.y() : -size.y(),
                                                i & 4 ? size.z() : -size.z()));
        }
        for (int i = 0; i < 20; ++i) {
          local.push_back(0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(size));
        }
        break;
      case qmp::robot::Geometry::Kind::Sphere:
        for (int i = 0; i < 30; ++i) {
          local.push_back(size[0] * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
        }
        break;
      case qmp::robot::Geometry::Kind::Cylinder:
        for (int i = 0; i < 30; ++i) {
          const double a = M_PI * u(rng);
          local.emplace_back(size[0] * std::cos(a), size[0] * std::sin(a),
                             (i % 2 ? 0.5 : -0.5) * size[1]);
        }
        break;
      case qmp::robot::Geometry::Kind::Mesh:
        local = s.shape.mesh->vertices;
        break;
    }
    for (const Eigen::Vector3d& p : local) points.emplace_back(s.link, s.origin * p);
  }
  return points;
}

struct Config {
  Eigen::Vector3d position;
  Eigen::Quaterniond rotation;
  std::vector<double> q;
  Eigen::Isometry3d pose() const {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = rotation.toRotationMatrix();
    p.translation() = position;
    return p;
  }
};

Config randomConfig(const qmp::robot::Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Config c;
  c.position = Eigen::Vector3d(u(rng), u(rng), u(rng));
  c.rotation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  for (const int j : model.dofJoints) {
    const qmp::robot::Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const double lower = joint.type == JointType::Continuous ? -M_PI : joint.lower;
    const double upper = joint.type == JointType::Continuous ? M_PI : joint.upper;
    c.q.push_back(lower + 0.5 * (u(rng) + 1.0) * (upper - lower));
  }
  return c;
}

Config interpolate(const Config& a, const Config& b, double s) {
  Config c;
  c.position = (1 - s) * a.position + s * b.position;
  c.rotation = a.rotation.slerp(s, b.rotation);
  for (std::size_t i = 0; i < a.q.size(); ++i) c.q.push_back((1 - s) * a.q[i] + s * b.q[i]);
  return c;
}

TEST(MaxDisplacement, BoundsThePathOfEverySampledPointBetweenRandomConfigurations) {
  const auto model = everyJointKind();
  const RobotGeometry geometry(*model);
  const RobotReach reach = computeReach(*model, geometry);
  std::mt19937 rng(2018);
  const auto points = samplePoints(geometry, rng);
  qmp::robot::Data data(*model);
  std::vector<Eigen::Vector3d> previous(points.size()), now(points.size());
  double tightest = 0.0;
  constexpr int kSteps = 40;
  for (int pair = 0; pair < 150; ++pair) {
    const Config a = randomConfig(*model, rng);
    Config b = randomConfig(*model, rng);
    if (pair % 3 == 0) b.position = a.position, b.rotation = a.rotation;  // fixed base
    const double bound = maxDisplacement(reach, a.pose(), a.q.data(), b.pose(), b.q.data());
    std::vector<double> length(points.size(), 0.0);
    for (int k = 0; k <= kSteps; ++k) {
      const Config c = interpolate(a, b, static_cast<double>(k) / kSteps);
      qmp::robot::forwardKinematics(*model, data, c.pose(), c.q.data());
      for (std::size_t i = 0; i < points.size(); ++i) {
        now[i] = data.linkPose[static_cast<std::size_t>(points[i].first)] * points[i].second;
        if (k > 0) length[i] += (now[i] - previous[i]).norm();
      }
      std::swap(previous, now);
    }
    const double longest = *std::max_element(length.begin(), length.end());
    ASSERT_LE(longest, bound * (1 + 1e-9)) << "pair " << pair;
    tightest = std::max(tightest, longest / bound);
  }
  // Conservative, but not absurdly so: some pair comes within 2x of the bound.
  EXPECT_GT(tightest, 0.5);
}

TEST(ComputeReach, OfOneRevoluteBarIsItsFarthestCornerFromTheAxis) {
  ModelBuilder b("base", {});
  b.add("bar", "base", JointType::Revolute, at(0, 0, 1), {0, 0, 1},
        {t::box({1.0, 0.2, 0.2}, at(0.5, 0, 0))});
  const auto model = b.build();
  const RobotReach reach = computeReach(*model, RobotGeometry(*model));
  ASSERT_EQ(reach.dofReach.size(), 1u);
  EXPECT_NEAR(reach.dofReach[0], std::sqrt(1.0 + 0.01), 1e-12);
  EXPECT_NEAR(reach.baseRadius, 1.0 + std::sqrt(1.0 + 0.01 + 0.01), 1e-12);
}

TEST(ComputeReach, AddsTheLeverBeyondTheNextJointAndThePrismaticTravel) {
  // Joint 1 about z at the origin; joint 2 (prismatic along x, 0.5 m of
  // travel) 1 m out; a 0.1 m ball on the slider.
  ModelBuilder b("base", {});
  b.add("arm", "base", JointType::Revolute, at(0, 0, 0), {0, 0, 1}, {});
  b.add("slider", "arm", JointType::Prismatic, at(1, 0, 0), {1, 0, 0},
        {t::sphere(0.1, at(0, 0, 0))}, -0.2, 0.5);
  const auto model = b.build();
  const RobotReach reach = computeReach(*model, RobotGeometry(*model));
  EXPECT_NEAR(reach.dofReach[0], 1.0 + 0.5 + 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(reach.dofReach[1], 1.0);
}

TEST(ComputeReach, TakesTheLargerOfAMimicOnAnotherBranchAndItsMaster) {
  ModelBuilder b("base", {});
  const int master = b.add("a", "base", JointType::Revolute, at(0, 0, 0), {0, 0, 1},
                           {t::sphere(0.1, at(1, 0, 0))});
  const int follower = b.add("b", "base", JointType::Revolute, at(0, 0, 0), {0, 0, 1},
                             {t::sphere(0.1, at(2, 0, 0))});
  b.mimic(follower, master, -3.0, 0.0);
  const auto model = b.build();
  const RobotReach reach = computeReach(*model, RobotGeometry(*model));
  ASSERT_EQ(reach.dofReach.size(), 1u);
  EXPECT_NEAR(reach.dofReach[0], 3.0 * 2.1, 1e-12);
}

TEST(ComputeReach, AddsAMimicBelowItsMasterWithItsMultiplier) {
  ModelBuilder b("base", {});
  const int master = b.add("a", "base", JointType::Revolute, at(0, 0, 0), {0, 0, 1},
                           {t::sphere(0.1, at(1, 0, 0))});
  const int follower =
      b.add("b", "a", JointType::Revolute, at(1, 0, 0), {0, 0, 1}, {t::sphere(0.1, at(1, 0, 0))});
  b.mimic(follower, master, -3.0, 0.0);
  const auto model = b.build();
  const RobotReach reach = computeReach(*model, RobotGeometry(*model));
  ASSERT_EQ(reach.dofReach.size(), 1u);
  EXPECT_NEAR(reach.dofReach[0], 2.1 + 3.0 * 1.1, 1e-12);
}

TEST(ComputeReach, LeavesOutInactiveLinks) {
  const auto model = t::planarArm();
  const RobotGeometry geometry(*model);
  const RobotReach all = computeReach(*model, geometry);
  const RobotReach lower = computeReach(*model, geometry, {true, true, false});
  EXPECT_GT(all.dofReach[0], 1.9);
  EXPECT_NEAR(lower.dofReach[0], std::hypot(1.0, 0.05), 1e-12);
  EXPECT_EQ(lower.dofReach[1], 0.0);
}

TEST(ComputeReach, IsNoLargerThanTheRobotLayersChainLengthBound) {
  // Cross-check with robot::jointReach, which bounds every link by a ball:
  // both are sound, and the shape-aware reach is the tighter of the two.
  const auto model = everyJointKind();
  const RobotGeometry geometry(*model);
  std::vector<double> radius(model->links.size(), -1.0);
  for (const LinkShape& s : geometry.shapes()) {
    double& r = radius[static_cast<std::size_t>(s.link)];
    r = std::max(r, boundingRadius(s.shape, s.origin));
  }
  const RobotReach reach = computeReach(*model, geometry);
  const std::vector<double> chain = qmp::robot::jointReach(*model, radius);
  ASSERT_EQ(chain.size(), reach.dofReach.size());
  for (std::size_t d = 0; d < chain.size(); ++d) {
    EXPECT_LE(reach.dofReach[d], chain[d] + 1e-12) << "dof " << d;
  }
  EXPECT_LE(reach.baseRadius, qmp::robot::rootReach(*model, radius) + 1e-12);
}

TEST(MaxDisplacement, AddsBaseTranslationBaseTurnAndDofTerms) {
  RobotReach reach;
  reach.baseRadius = 2.0;
  reach.dofReach = {0.5, 1.0};
  const double q1[2] = {0.0, 1.0};
  const double q2[2] = {-1.0, 1.5};
  EXPECT_DOUBLE_EQ(maxDisplacement(reach, 3.0, 0.25, q1, q2), 3.0 + 0.5 + 0.5 + 0.5);
  const Eigen::Isometry3d from = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d to = turned({0, 0, 1}, -0.25, {0, 3, 4});
  EXPECT_NEAR(maxDisplacement(reach, from, q1, to, q2), 5.0 + 0.5 + 1.0, 1e-12);
}

TEST(ThinnestPart, IsTheThinnestShapeOfTheActiveLinks) {
  const auto model = t::planarArm();
  const RobotGeometry geometry(*model);
  EXPECT_DOUBLE_EQ(thinnestPart(geometry), 0.1);
  EXPECT_DOUBLE_EQ(thinnestPart(geometry, {true, false, false}), 0.1);
  const auto tree = everyJointKind();
  EXPECT_DOUBLE_EQ(thinnestPart(RobotGeometry(*tree)), 0.02);  // the finger
  EXPECT_TRUE(std::isinf(thinnestPart(geometry, {false, false, false})));
}

}  // namespace
