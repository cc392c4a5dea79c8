// The independent path check of `qmp check`, on the double L of examples/.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmp/error.h"
#include "qmp/problem/build.h"
#include "qmp/problem/builtin.h"
#include "qmp/problem/check_path.h"

namespace qmp::problem {
namespace {

const Problem& doubleL() {
  static const Problem p = loadProblemFile(std::string(QMP_SOURCE_DIR) + "/examples/double_l.yaml");
  return p;
}

/// A waypoint of the double L: the base at (x, y, z) with the start's rotation.
std::vector<double> at(double x, double y, double z) {
  std::vector<double> w = doubleL().start;
  w[0] = x;
  w[1] = y;
  w[2] = z;
  return w;
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(CheckPath, ASegmentThroughTheWallBetweenFreeWaypointsIsNamed) {
  const Problem& p = doubleL();
  // Both waypoints beside the wall are free; the straight segment between
  // them crosses the wall below the hole (y = -5).
  const std::vector<std::vector<double>> path = {p.start, at(2.5, -5, 0), at(-2.5, -5, 0), p.goal};
  const PathCheck check = checkPath(p, path);
  EXPECT_FALSE(check.valid);
  EXPECT_EQ(check.segment, 1);
  EXPECT_EQ(check.state, -1);
  EXPECT_HAS(check.reason, "segment 1 (state 1 -> 2) is in collision at fraction ");
  EXPECT_TRUE(check.metric);
  EXPECT_DOUBLE_EQ(check.step, 0.002);  // the certificate's step
  // Checked state by state up to the fault: more checks than waypoints.
  EXPECT_GT(check.checks, 100u);
}

TEST(CheckPath, AWaypointInTheWallOrOutOfBoundsNamesTheSegmentAndTheState) {
  const Problem& p = doubleL();
  const PathCheck wall = checkPath(p, {p.start, at(-0.1, -5, 0), p.goal});
  EXPECT_FALSE(wall.valid);
  EXPECT_EQ(wall.segment, 0);
  EXPECT_HAS(wall.reason, "segment 0 (state 0 -> 1): state 1 is in collision");
  const PathCheck out = checkPath(p, {p.start, at(3, 0, 9), p.goal});  // bounds: z <= 4
  EXPECT_FALSE(out.valid);
  EXPECT_HAS(out.reason, "state 1 is out of the bounds");
  std::vector<double> notUnit = at(3, 0, 0);
  notUnit[6] = 2.0;  // qw: the quaternion (0, 0, 0, 2)
  const PathCheck rotation = checkPath(p, {notUnit, p.goal});
  EXPECT_HAS(rotation.reason, "state 0 is out of the bounds (or has a rotation that is not a unit");
}

TEST(CheckPath, EndpointsMustBeTheStartAndTheGoalWithinTheTolerance) {
  const Problem& p = doubleL();
  std::vector<double> nearStart = p.start;
  nearStart[0] += kEndpointTolerance / 10;
  const PathCheck shifted = checkPath(p, {nearStart, at(3, 0, 9), p.goal});
  EXPECT_HAS(shifted.reason, "state 1");  // past the start check
  nearStart[0] += kEndpointTolerance * 10;
  EXPECT_HAS(checkPath(p, {nearStart, p.goal}).reason,
             "the first waypoint is not the problem's start");
  EXPECT_HAS(checkPath(p, {p.start, p.start}).reason,
             "the last waypoint (state 1) is not the problem's goal");
}

TEST(CheckPath, ACoarserStepChecksFewerStatesAndAFinerOneMore) {
  const Problem& p = doubleL();
  // A free path far from the wall: start -> beside it -> back.
  const std::vector<std::vector<double>> path = {p.start, at(3, -3, 0), p.start};
  ASSERT_FALSE(checkPath(p, path).valid);  // ends at the start, not the goal
  Problem free = doubleL();
  free.goal = p.start;
  const PathCheck fine = checkPath(free, path, 0.001);
  const PathCheck standard = checkPath(free, path);
  const PathCheck coarse = checkPath(free, path, 0.1);
  ASSERT_TRUE(fine.valid) << fine.reason;
  ASSERT_TRUE(standard.valid) << standard.reason;
  ASSERT_TRUE(coarse.valid) << coarse.reason;
  EXPECT_GT(fine.checks, standard.checks);
  EXPECT_GT(standard.checks, coarse.checks);
  EXPECT_THROW(checkPath(free, path, 0.0), InputError);
  EXPECT_THROW(checkPath(free, path, -1.0), InputError);
}

TEST(CheckPath, ABuiltinProblemIsCheckedInItsSpacesDistanceAndAgreesWithItsCertificate) {
  for (const char* name : {"builtin:hypercube-4", "builtin:planar-arm", "builtin:double-l"}) {
    const Problem p = makeBuiltin(name);
    // The straight path, and one through the middle of the space.
    // The start, moved in its first two coordinates (never a quaternion's).
    std::vector<double> middle = p.start;
    middle[0] += 0.6 * (p.goal[0] - p.start[0]);
    middle[1] += 0.2 * (p.goal[1] - p.start[1]);
    for (const auto& waypoints : {std::vector<std::vector<double>>{p.start, p.goal},
                                  std::vector<std::vector<double>>{p.start, middle, p.goal}}) {
      ompl::geometric::PathGeometric path(p.full());
      for (const auto& w : waypoints) {
        ompl::base::ScopedState<> s(p.full());
        p.full()->getStateSpace()->copyFromReals(s.get(), w);
        path.append(s.get());
      }
      const PathCheck check = checkPath(p, waypoints);
      const Certificate cert = p.certify(path);
      EXPECT_EQ(check.valid, cert.valid) << name << ": " << check.reason << " / " << cert.reason;
      if (!check.valid && !cert.valid) {
        EXPECT_EQ(check.segment, cert.segment) << name;
      }
    }
  }
}

}  // namespace
}  // namespace qmp::problem
