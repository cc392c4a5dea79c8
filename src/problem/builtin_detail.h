// Internal to src/problem/: the pieces each built-in problem is made of.
#pragma once

#include <functional>
#include <string>

#include <ompl/base/StateValidityChecker.h>

#include "qmp/collision/motion_validator.h"
#include "qmp/problem/builtin.h"
#include "qmp/problem/problem.h"

namespace qmp::problem::detail {

/// The collision-free test of one nested robot.
using FreeTest = std::function<bool(const ompl::base::State*)>;

/// Bounds first, then the nested robot's collision test. The test owns its
/// geometry and keeps no scratch, so the checker is reentrant.
class NestedRobotChecker : public ompl::base::StateValidityChecker {
 public:
  NestedRobotChecker(const ompl::base::SpaceInformationPtr& si, FreeTest isFree);
  bool isValid(const ompl::base::State* state) const override;

 private:
  FreeTest isFree_;
};

/// Everything needed to build a level's SpaceInformation. `makeFreeTest` is
/// called once per SpaceInformation, so that each checker gets its own
/// geometry (the certifier's checker is independent of the planners').
struct BuiltinLevel {
  std::string name;
  std::string description;  ///< the nested robot, for Level::description
  ompl::base::StateSpacePtr space;
  std::function<FreeTest()> makeFreeTest;
  collision::DisplacementBound bound;
  double resolution{0.0};  ///< planning resolution, metres of displacement
};

/// The level's SpaceInformation with its checker and a
/// DisplacementMotionValidator, already set up.
Level makeLevel(const BuiltinLevel& spec);

/// The shared certifier (certify.h) on a SpaceInformation of its own, on the
/// full robot's space, checking segments at `fineResolution`.
Certifier makeBuiltinCertifier(const BuiltinLevel& full, double fineResolution);

/// Shortest signed angle from a to b, in [-pi, pi].
double angleDifference(double a, double b);

/// ||dp|| + radius * |dtheta| on SE2 (a point at distance <= radius from the
/// body origin moves at most that far under OMPL's SE2 interpolation).
collision::DisplacementBound se2Bound(double radius);
/// ||dp|| + radius * (rotation angle) on SE3.
collision::DisplacementBound se3Bound(double radius);
/// Euclidean distance on R^n.
collision::DisplacementBound euclideanBound(unsigned dimension);

/// "disk r=0.12 m (0.1 m x delta 1.2)".
std::string describeInflatedDisk(const std::string& shape, double inscribed, double delta);
/// Tells the user that delta > 1 makes the level-1 robot stick out of the
/// full robot, so feasibility there is no longer a necessary condition.
void addInflationNotice(Problem& problem, const std::string& shape, double inscribed, double delta);

/// Fine resolution (metres) used by the certifiers of metric problems.
constexpr double kCertifyResolution = 0.002;

/// builtin:hypercube-N (step 1: levels R^2 < R^3 < ... < R^N) or
/// builtin:hypercube-N-step-S (levels R^2 < R^(2+S) < R^(2+2S) < ... < R^N).
struct HypercubeSpec {
  int dimension{0};
  int step{1};
};
Problem makeHypercube(const HypercubeSpec& spec, const BuiltinOptions& options);
Problem makePlanarArm(const BuiltinOptions& options);
Problem makeNonsimple(const BuiltinOptions& options);
Problem makeSpurious(const BuiltinOptions& options);
Problem makeDoubleL(const BuiltinOptions& options);

}  // namespace qmp::problem::detail
