// builtin:hypercube-N: the unit cube [0,1]^N whose free space is a corridor
// of width w along its edges, from the origin to (1, ..., 1): the robot first
// moves along axis 0, then axis 1, and so on. A level keeps the first d
// coordinates and applies the same rule to them, which makes every level's
// robot nested in the next: d = 2, 3, ..., N (the chain of OMPL's multilevel
// demos), or with builtin:hypercube-N-step-S, d = 2, 2 + S, 2 + 2S, ..., N. The corridor is a union
// of boxes, so motions and the certificate are checked exactly (hypercube_corridor.h).
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "builtin_detail.h"
#include "hypercube_corridor.h"

namespace qmp::problem::detail {

namespace ob = ompl::base;

namespace {

constexpr double kCorridorWidth = 0.1;
/// Where a blocked motion's last valid state may lie: on a grid of this
/// spacing along the motion, as with a sampling validator of this resolution.
constexpr double kStep = kCorridorWidth / 10.0;
constexpr double kEpsilon = 0.01;

Level cubeLevel(unsigned dimension) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<CorridorValidityChecker>(si, kCorridorWidth));
  si->setMotionValidator(std::make_shared<CorridorMotionValidator>(si, kCorridorWidth, kStep));
  si->setup();
  Level level;
  level.name = "R" + std::to_string(dimension);
  level.si = si;
  level.description = "the corridor rule on the first " + std::to_string(dimension) +
                      " coordinates; motions checked exactly (blocked ones stop on a " +
                      std::to_string(kStep).substr(0, 4) + " grid)";
  level.resolution = kStep;
  return level;
}

}  // namespace

Problem makeHypercube(const HypercubeSpec& spec, const BuiltinOptions& options) {
  Problem p;
  p.name = "builtin:hypercube-" + std::to_string(spec.dimension);
  if (spec.step != 1) p.name += "-step-" + std::to_string(spec.step);
  const auto n = static_cast<unsigned>(spec.dimension);
  const auto step = static_cast<unsigned>(spec.step);
  for (unsigned k = 2; k < n; k += step) p.levels.push_back(cubeLevel(k));
  p.levels.push_back(cubeLevel(n));
  p.start.assign(n, 0.0);
  p.goal.assign(n, 1.0);
  for (unsigned i = 0; i < n; ++i) p.coordinateNames.push_back("q" + std::to_string(i));
  p.epsilon = kEpsilon;
  p.delta = options.delta;                               // no disk/sphere level: unused
  p.certify = makeCorridorCertifier(n, kCorridorWidth);  // exact: resolution 0
  return p;
}

}  // namespace qmp::problem::detail
