// builtin:double-l: the double L-shape through a square hole in a wall
// (van den Berg and Overmars 2005; the paper's first experiment), checked
// with FCL. Level 1 is a sphere at the body origin (inside the central box),
// level 2 the rigid body in SE3.
//
// Planning resolution rule: half the thinnest part of robot or wall (both
// 0.2 m here), so 0.1 m of displacement of the farthest robot point.
#include <cmath>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "builtin_detail.h"
#include "qmp/collision/rigid_body.h"

namespace qmp::problem::detail {

namespace ob = ompl::base;
using collision::Primitive;
using collision::RigidBodyScene;
using V3 = Eigen::Vector3d;

namespace {

constexpr double kThinnest = 0.2;         // the robot's boxes, and the wall
constexpr double kInscribedRadius = 0.1;  // of box A, about the body origin
constexpr double kEpsilon = 0.01;         // free-floating (paper)

std::vector<Primitive> doubleL() {
  return {
      Primitive::box({1.5, 0.2, 0.2}, {0.0, 0.0, 0.0}),     // A, holds the origin
      Primitive::box({0.2, 0.2, 1.5}, {-0.65, 0.0, 0.85}),  // B
      Primitive::box({0.2, 1.5, 0.2}, {0.65, 0.85, 0.0}),   // C
      Primitive::box({0.2, 0.2, 1.5}, {0.65, 1.5, -0.85}),  // D
  };
}

/// The wall x in [-0.2, 0] minus the hole y in [0.231, 1.785], z in [-0.796, 0.758].
std::vector<Primitive> wallWithHole() {
  constexpr double x0 = -0.2, x1 = 0.0, y0 = -11.0, y1 = 13.0, z0 = -12.0, z1 = 12.0;
  constexpr double hy0 = 0.231, hy1 = 1.785, hz0 = -0.796, hz1 = 0.758;
  return {
      Primitive::boxBetween({x0, y0, z0}, {x1, y1, hz0}),    // below the hole
      Primitive::boxBetween({x0, y0, hz1}, {x1, y1, z1}),    // above
      Primitive::boxBetween({x0, y0, hz0}, {x1, hy0, hz1}),  // beside, low y
      Primitive::boxBetween({x0, hy1, hz0}, {x1, y1, hz1}),  // beside, high y
  };
}

ob::RealVectorBounds positionBounds() {
  ob::RealVectorBounds b(3);
  b.setLow(0, -8.0);
  b.setHigh(0, 8.0);
  b.setLow(1, -8.0);
  b.setHigh(1, 8.0);
  b.setLow(2, -4.0);
  b.setHigh(2, 4.0);
  return b;
}

Eigen::Isometry3d poseOf(const ob::SE3StateSpace::StateType* q) {
  const auto& r = q->rotation();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  pose.translation() = V3(q->getX(), q->getY(), q->getZ());
  return pose;
}

}  // namespace

Problem makeDoubleL(const BuiltinOptions& options) {
  const double resolution = 0.5 * kThinnest;

  BuiltinLevel sphere;
  sphere.name = "sphere";
  sphere.description = describeInflatedDisk("sphere", kInscribedRadius, options.delta) +
                       " at the body origin, inside box A";
  auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
  r3->setBounds(positionBounds());
  sphere.space = r3;
  const double radius = kInscribedRadius * options.delta;
  sphere.makeFreeTest = [radius] {
    auto scene = std::make_shared<const RigidBodyScene>(
        std::vector<Primitive>{Primitive::sphere(radius, V3::Zero())}, wallWithHole());
    return [scene](const ob::State* s) {
      const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = V3(v[0], v[1], v[2]);
      return !scene->collides(pose);
    };
  };
  sphere.bound = euclideanBound(3);
  sphere.resolution = resolution;

  BuiltinLevel body;
  body.name = "double-L";
  body.description = "four boxes 0.2 m thick (A 1.5 long along x, B and D along z, C along y)";
  auto se3 = std::make_shared<ob::SE3StateSpace>();
  se3->setBounds(positionBounds());
  body.space = se3;
  body.makeFreeTest = [] {
    auto scene = std::make_shared<const RigidBodyScene>(doubleL(), wallWithHole());
    return [scene](const ob::State* s) {
      return !scene->collides(poseOf(s->as<ob::SE3StateSpace::StateType>()));
    };
  };
  body.bound = se3Bound(RigidBodyScene(doubleL(), {}).bodyRadius());
  body.resolution = resolution;

  Problem p;
  p.name = "builtin:double-l";
  p.levels.push_back(makeLevel(sphere));
  p.levels.push_back(makeLevel(body));
  const double h = std::sqrt(0.5);
  p.start = {3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0};  // identity orientation
  p.goal = {-3.0, -1.0, 0.45, 0.0, 0.0, h, h};    // a quarter turn about z
  p.coordinateNames = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  p.epsilon = kEpsilon;
  p.delta = options.delta;
  p.certify = makeBuiltinCertifier(body, kCertifyResolution);
  addInflationNotice(p, "sphere", kInscribedRadius, options.delta);
  return p;
}

}  // namespace qmp::problem::detail
