#include "qmp/collision/geometry2d.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

using qmp::collision::Disk;
using qmp::collision::intersects;
using qmp::collision::OrientedRect;
using qmp::collision::PlanarScene;
using qmp::collision::Pose2;
using qmp::collision::Segment;

const double kPi = std::acos(-1.0);

OrientedRect rect(double cx, double cy, double hx, double hy, double angle) {
  OrientedRect r;
  r.centre = {cx, cy};
  r.halfExtents = {hx, hy};
  r.angle = angle;
  return r;
}

TEST(Geometry2d, AlignedRectanglesOverlapExactlyWhenTheirIntervalsDo) {
  const auto a = OrientedRect::fromBounds(0, 0, 1, 1);
  EXPECT_TRUE(intersects(a, OrientedRect::fromBounds(0.5, 0.5, 2, 2)));
  EXPECT_TRUE(intersects(a, OrientedRect::fromBounds(1.0, 0.0, 2, 1)));  // touching
  EXPECT_FALSE(intersects(a, OrientedRect::fromBounds(1.001, 0, 2, 1)));
  EXPECT_FALSE(intersects(a, OrientedRect::fromBounds(0, 1.001, 1, 2)));
}

TEST(Geometry2d, RotatedRectanglesAreSeparatedByTheirOwnAxes) {
  const auto square = OrientedRect::fromBounds(0, 0, 1, 1);
  // A diamond (a unit square turned 45 deg, vertices 0.707 from its centre)
  // on the diagonal beyond the square's corner (1, 1), offset c per axis: its
  // edge x + y = 2 + 2c - 0.707 clears the corner iff c > 0.354, but the
  // square's own axes separate them only for c > 0.707.
  EXPECT_FALSE(intersects(square, rect(1.8, 1.8, 0.5, 0.5, kPi / 4)));
  EXPECT_FALSE(intersects(square, rect(1.5, 1.5, 0.5, 0.5, kPi / 4)));  // needs the diamond's axes
  EXPECT_TRUE(intersects(square, rect(1.3, 1.3, 0.5, 0.5, kPi / 4)));
  EXPECT_TRUE(intersects(square, rect(0.5, 0.5, 0.1, 0.1, 0.3)));  // inside
}

TEST(Geometry2d, DisksAndSegmentsMeetRectanglesWhereTheGeometrySays) {
  const auto square = OrientedRect::fromBounds(0, 0, 1, 1);
  EXPECT_TRUE(intersects(square, Disk{{1.5, 0.5}, 0.5}));
  EXPECT_FALSE(intersects(square, Disk{{1.5, 0.5}, 0.49}));
  // Near a corner the distance is Euclidean, not per axis.
  EXPECT_FALSE(intersects(square, Disk{{1.3, 1.3}, 0.4}));
  EXPECT_TRUE(intersects(square, Disk{{1.3, 1.3}, 0.43}));
  EXPECT_TRUE(intersects(Disk{{0, 0}, 1}, Disk{{1.9, 0}, 1}));
  EXPECT_FALSE(intersects(Disk{{0, 0}, 1}, Disk{{2.1, 0}, 1}));

  EXPECT_TRUE(intersects(Segment{{-1, 0.5}, {2, 0.5}}, square));      // straight through
  EXPECT_FALSE(intersects(Segment{{1.2, 0}, {2, 1}}, square));        // beside it
  EXPECT_FALSE(intersects(Segment{{0.8, 1.3}, {1.3, 0.8}}, square));  // past the corner
  EXPECT_TRUE(intersects(Segment{{0.8, 1.1}, {1.1, 0.8}}, square));   // across the corner
  EXPECT_TRUE(intersects(Segment{{0, 0}, {2, 0}}, Disk{{1, 0.5}, 0.5}));
  EXPECT_FALSE(intersects(Segment{{0, 0}, {2, 0}}, Disk{{3, 0.5}, 0.5}));
}

TEST(Geometry2d, AlongSegmentBuildsALinkOfTheGivenWidth) {
  const auto link = OrientedRect::alongSegment({0, 0}, {0, 2}, 0.1);
  EXPECT_NEAR(link.centre.y(), 1.0, 1e-12);
  EXPECT_NEAR(link.halfExtents.x(), 1.0, 1e-12);
  EXPECT_NEAR(link.halfExtents.y(), 0.05, 1e-12);
  EXPECT_TRUE(intersects(link, Disk{{0.1, 1.9}, 0.06}));
  EXPECT_FALSE(intersects(link, Disk{{0.1, 1.9}, 0.04}));
  EXPECT_NEAR(qmp::collision::farthestPoint(link), std::hypot(2.0, 0.05), 1e-12);
}

TEST(Geometry2d, APlanarSceneMovesItsBodyByThePose) {
  // A 1 x 0.2 bar at the origin and a wall at x in [2, 3].
  const PlanarScene scene({OrientedRect::fromBounds(-0.5, -0.1, 0.5, 0.1)}, {},
                          {OrientedRect::fromBounds(2, -5, 3, 5)});
  EXPECT_FALSE(scene.collides({0, 0, 0}));
  EXPECT_FALSE(scene.collides({1.45, 0, 0}));
  EXPECT_TRUE(scene.collides({1.55, 0, 0}));
  EXPECT_FALSE(scene.collides({1.85, 0, kPi / 2}));  // turned, the bar is only 0.2 wide in x
  EXPECT_NEAR(scene.bodyRadius(), std::hypot(0.5, 0.1), 1e-12);
  const Pose2 pose{1, 2, kPi / 2};
  EXPECT_NEAR(pose.apply({1, 0}).x(), 1.0, 1e-12);
  EXPECT_NEAR(pose.apply({1, 0}).y(), 3.0, 1e-12);
}

}  // namespace
