// builtin:nonsimple and builtin:spurious: planar rigid bodies in SE2 with a
// disk nested at the body origin (level R2), after the paper's Figs. 6 and 7.
// All lengths in metres; every obstacle and every body part is at least 0.2
// thick, so the planning resolution is half the body's thinnest part.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <boost/math/constants/constants.hpp>

#include "builtin_detail.h"
#include "qmp/collision/geometry2d.h"

namespace qmp::problem::detail {

namespace ob = ompl::base;
using collision::Disk;
using collision::OrientedRect;
using collision::PlanarScene;
using collision::Pose2;

namespace {

constexpr double kPi = boost::math::constants::pi<double>();
constexpr double kEpsilon = 0.01;  // planar rigid bodies count as free-floating

struct PlanarRigidSpec {
  std::string name;
  std::string robotName;
  std::string robotDescription;
  std::vector<OrientedRect> body;  ///< in the body frame
  double inscribedRadius{0.0};     ///< of the disk at the body origin, before delta
  double thinnest{0.0};            ///< of the body's parts
  std::vector<OrientedRect> obstacles;
  double xmin{0}, xmax{0}, ymin{0}, ymax{0};  ///< bounds of the body origin
  std::vector<double> start, goal;            ///< x, y, theta
};

Problem makePlanarRigid(const PlanarRigidSpec& s, const BuiltinOptions& options) {
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, s.xmin);
  bounds.setHigh(0, s.xmax);
  bounds.setLow(1, s.ymin);
  bounds.setHigh(1, s.ymax);
  const double resolution = 0.5 * s.thinnest;

  BuiltinLevel disk;
  disk.name = "disk";
  disk.description =
      describeInflatedDisk("disk", s.inscribedRadius, options.delta) + " at the body origin";
  auto r2 = std::make_shared<ob::RealVectorStateSpace>(2);
  r2->setBounds(bounds);
  disk.space = r2;
  const double radius = s.inscribedRadius * options.delta;
  const auto obstacles = s.obstacles;
  disk.makeFreeTest = [radius, obstacles] {
    auto scene = std::make_shared<const PlanarScene>(
        std::vector<OrientedRect>{}, std::vector<Disk>{{{0.0, 0.0}, radius}}, obstacles);
    return [scene](const ob::State* st) {
      const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
      return !scene->collides({v[0], v[1], 0.0});
    };
  };
  disk.bound = euclideanBound(2);
  disk.resolution = resolution;

  BuiltinLevel rigid;
  rigid.name = s.robotName;
  rigid.description = s.robotDescription;
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  se2->setBounds(bounds);
  rigid.space = se2;
  const auto body = s.body;
  rigid.makeFreeTest = [body, obstacles] {
    auto scene = std::make_shared<const PlanarScene>(body, std::vector<Disk>{}, obstacles);
    return [scene](const ob::State* st) {
      const auto* q = st->as<ob::SE2StateSpace::StateType>();
      return !scene->collides({q->getX(), q->getY(), q->getYaw()});
    };
  };
  rigid.bound = se2Bound(PlanarScene(body, {}, {}).bodyRadius());
  rigid.resolution = resolution;

  Problem p;
  p.name = s.name;
  p.levels.push_back(makeLevel(disk));
  p.levels.push_back(makeLevel(rigid));
  p.start = s.start;
  p.goal = s.goal;
  p.coordinateNames = {"x", "y", "theta"};
  p.epsilon = kEpsilon;
  p.delta = options.delta;
  p.certify = makeBuiltinCertifier(rigid, kCertifyResolution);
  addInflationNotice(p, "disk", s.inscribedRadius, options.delta);
  return p;
}

}  // namespace

// A 1.0 x 0.2 rectangle drives from a closed-ended corridor (0.4 high, far
// too low to turn in: turning needs 1.0) into a 1.6 x 1.6 dead-end room,
// turns around there, and comes back out to a goal that lies behind its
// start, facing the other way. The disk's path goes out and back along the
// same corridor, so its projection to R2 runs over itself (non-simple),
// while the SE2 path is simple because the heading differs on the way back.
Problem makeNonsimple(const BuiltinOptions& options) {
  PlanarRigidSpec s;
  s.name = "builtin:nonsimple";
  s.robotName = "rectangle";
  s.robotDescription = "rectangle 1.0 m x 0.2 m, origin at its centre";
  s.body = {OrientedRect::fromBounds(-0.5, -0.1, 0.5, 0.1)};
  s.inscribedRadius = 0.1;
  s.thinnest = 0.2;
  // Free space: corridor [0, 6] x [-0.2, 0.2] and room [6, 7.6] x [-0.8, 0.8].
  s.obstacles = {
      OrientedRect::fromBounds(-0.3, 0.2, 6.0, 1.1),    // corridor ceiling
      OrientedRect::fromBounds(-0.3, -1.1, 6.0, -0.2),  // corridor floor
      OrientedRect::fromBounds(-0.3, -0.2, 0.0, 0.2),   // corridor's closed end
      OrientedRect::fromBounds(6.0, 0.8, 7.9, 1.1),     // room ceiling
      OrientedRect::fromBounds(6.0, -1.1, 7.9, -0.8),   // room floor
      OrientedRect::fromBounds(7.6, -0.8, 7.9, 0.8),    // room's far wall
  };
  s.xmin = 0.0;
  s.xmax = 7.6;
  s.ymin = -0.8;
  s.ymax = 0.8;
  s.start = {2.5, 0.0, 0.0};
  s.goal = {1.0, 0.0, -kPi};  // OMPL's SO2 range is [-pi, pi)
  return makePlanarRigid(s, options);
}

// An L of two 1.0 x 0.25 arms sharing a 0.25 x 0.25 corner square (the body
// origin) must cross a 10 x 6 room past a 2 x 4 block. The passage below the
// block is 0.5 high: the disk passes, the L cannot (no strip thinner than
// 0.7 holds it), so the disk's shortest path is spurious. The passage above
// is 1.5 high and lets the L through.
Problem makeSpurious(const BuiltinOptions& options) {
  PlanarRigidSpec s;
  s.name = "builtin:spurious";
  s.robotName = "L-shape";
  s.robotDescription = "L of two 1.0 m x 0.25 m arms, origin at the shared corner square's centre";
  s.body = {
      OrientedRect::fromBounds(-0.125, -0.125, 0.875, 0.125),  // arm along x, with the corner
      OrientedRect::fromBounds(-0.125, 0.125, 0.125, 0.875),   // arm along y
  };
  s.inscribedRadius = 0.125;  // of the corner square
  s.thinnest = 0.25;
  // Free space: [0, 10] x [0, 6] minus the block [4, 6] x [0.5, 4.5].
  s.obstacles = {
      OrientedRect::fromBounds(4.0, 0.5, 6.0, 4.5),     // the block
      OrientedRect::fromBounds(-0.5, -0.5, 10.5, 0.0),  // floor
      OrientedRect::fromBounds(-0.5, 6.0, 10.5, 6.5),   // ceiling
      OrientedRect::fromBounds(-0.5, 0.0, 0.0, 6.0),    // left wall
      OrientedRect::fromBounds(10.0, 0.0, 10.5, 6.0),   // right wall
  };
  s.xmin = 0.0;
  s.xmax = 10.0;
  s.ymin = 0.0;
  s.ymax = 6.0;
  s.start = {1.5, 1.0, 0.0};
  s.goal = {8.5, 1.0, 0.5 * kPi};
  return makePlanarRigid(s, options);
}

}  // namespace qmp::problem::detail
