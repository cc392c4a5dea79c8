// builtin:planar-arm: the fixed-base 2-link planar arm of the paper's Fig. 2
// among four rectangular obstacles. Level 1 is the first link alone (SO2),
// level 2 the whole arm (SO2 x SO2, the second angle relative to the first).
//
// The inner obstacle, below the base, blocks the first link when it points
// down, so the arm cannot turn the short way from its start (pointing down
// and right) to its goal (down and left) and must sweep the long way round,
// over the top. The three outer obstacles, right, above and left of the
// base at 1.3 to 1.6 m, are beyond the first link's reach but in the way of
// the stretched arm, so the arm must fold its second link to pass each one.
#include <algorithm>
#include <cmath>

#include <ompl/base/spaces/SO2StateSpace.h>

#include "builtin_detail.h"
#include "qmp/collision/geometry2d.h"

namespace qmp::problem::detail {

namespace ob = ompl::base;
using collision::OrientedRect;

namespace {

constexpr double kLink1 = 1.0;
constexpr double kLink2 = 0.8;
constexpr double kLinkWidth = 0.05;
constexpr double kObstacleThickness = 0.3;
constexpr double kEpsilon = 0.1;  // fixed base (paper)

std::vector<OrientedRect> armObstacles() {
  return {
      OrientedRect::fromBounds(-0.15, -0.8, 0.15, -0.5),  // inner, below the base
      OrientedRect::fromBounds(1.3, -0.15, 1.6, 0.15),    // outer, right
      OrientedRect::fromBounds(-0.15, 1.3, 0.15, 1.6),    // outer, above
      OrientedRect::fromBounds(-1.6, -0.15, -1.3, 0.15),  // outer, left
  };
}

bool hitsAny(const OrientedRect& link, const std::vector<OrientedRect>& obstacles) {
  for (const auto& o : obstacles)
    if (collision::intersects(o, link)) return true;
  return false;
}

/// Links are rectangles of width kLinkWidth along the segments base-elbow and elbow-tip.
bool armFree(double q1, double q2, bool withSecondLink,
             const std::vector<OrientedRect>& obstacles) {
  const Eigen::Vector2d elbow(kLink1 * std::cos(q1), kLink1 * std::sin(q1));
  if (hitsAny(OrientedRect::alongSegment(Eigen::Vector2d::Zero(), elbow, kLinkWidth), obstacles))
    return false;
  if (!withSecondLink) return true;
  const Eigen::Vector2d tip =
      elbow + kLink2 * Eigen::Vector2d(std::cos(q1 + q2), std::sin(q1 + q2));
  return !hitsAny(OrientedRect::alongSegment(elbow, tip, kLinkWidth), obstacles);
}

double so2Value(const ob::State* s) { return s->as<ob::SO2StateSpace::StateType>()->value; }

}  // namespace

Problem makePlanarArm(const BuiltinOptions& options) {
  // Farthest point of a link from its joint: the corner of its rectangle.
  const double reach1 = std::hypot(kLink1, 0.5 * kLinkWidth);
  const double reach2 = std::hypot(kLink2, 0.5 * kLinkWidth);
  const double resolution = 0.5 * std::min(kLinkWidth, kObstacleThickness);

  BuiltinLevel link1;
  link1.name = "link1";
  link1.description = "link 1 alone: 1.0 m x 0.05 m from the base";
  link1.space = std::make_shared<ob::SO2StateSpace>();
  link1.makeFreeTest = [] {
    return [obstacles = armObstacles()](const ob::State* s) {
      return armFree(so2Value(s), 0.0, false, obstacles);
    };
  };
  link1.bound = [reach1](const ob::State* a, const ob::State* b) {
    return reach1 * std::abs(angleDifference(so2Value(a), so2Value(b)));
  };
  link1.resolution = resolution;

  BuiltinLevel arm;
  arm.name = "arm";
  arm.description = "both links: 1.0 m and 0.8 m, 0.05 m wide";
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  compound->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  compound->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  compound->lock();
  arm.space = compound;
  arm.makeFreeTest = [] {
    return [obstacles = armObstacles()](const ob::State* s) {
      const auto* c = s->as<ob::CompoundStateSpace::StateType>();
      return armFree(so2Value((*c)[0]), so2Value((*c)[1]), true, obstacles);
    };
  };
  // Turning joint 1 moves every point at most (reach of the whole arm) per
  // radian; turning joint 2 moves the second link's points at most reach2.
  arm.bound = [reach2](const ob::State* s1, const ob::State* s2) {
    const auto* a = s1->as<ob::CompoundStateSpace::StateType>();
    const auto* b = s2->as<ob::CompoundStateSpace::StateType>();
    const double d1 = std::abs(angleDifference(so2Value((*a)[0]), so2Value((*b)[0])));
    const double d2 = std::abs(angleDifference(so2Value((*a)[1]), so2Value((*b)[1])));
    return d1 * (kLink1 + reach2) + d2 * reach2;
  };
  arm.resolution = resolution;

  Problem p;
  p.name = "builtin:planar-arm";
  p.levels.push_back(makeLevel(link1));
  p.levels.push_back(makeLevel(arm));
  p.start = {-1.1, 0.0};
  p.goal = {-2.04, -0.5};
  p.coordinateNames = {"q0", "q1"};
  p.epsilon = kEpsilon;
  p.delta = options.delta;  // the nested link is not inflated: unused
  p.certify = makeBuiltinCertifier(arm, kCertifyResolution);
  return p;
}

}  // namespace qmp::problem::detail
