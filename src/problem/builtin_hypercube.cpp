// builtin:hypercube-N: the unit cube [0,1]^N whose free space is a corridor
// of width w along its edges, from the origin to (1, ..., 1): the robot first
// moves along axis 0, then axis 1, and so on. Level k keeps the first k + 1
// coordinates (R^2, ..., R^N) and applies the same rule to them, which makes
// every level's robot nested in the next.
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "builtin_detail.h"

namespace qmp::problem::detail {

namespace ob = ompl::base;

namespace {

constexpr double kCorridorWidth = 0.1;
constexpr double kResolution = kCorridorWidth / 10.0;
constexpr double kCertifyHypercube = 0.001;
constexpr double kEpsilon = 0.01;

/// In the corridor iff, with k the highest coordinate above w, all
/// coordinates below k are at least 1 - w (those above k are <= w by choice of k).
bool inCorridor(const double* s, unsigned dimension) {
  int k = -1;
  for (int i = static_cast<int>(dimension) - 1; i >= 0; --i) {
    if (s[i] > kCorridorWidth) {
      k = i;
      break;
    }
  }
  for (int i = 0; i < k; ++i)
    if (s[i] < 1.0 - kCorridorWidth) return false;
  return true;
}

BuiltinLevel cubeLevel(unsigned dimension) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
  space->setBounds(0.0, 1.0);
  BuiltinLevel spec;
  spec.name = "R" + std::to_string(dimension);
  spec.description = "the corridor rule on the first " + std::to_string(dimension) + " coordinates";
  spec.space = space;
  spec.makeFreeTest = [dimension] {
    return [dimension](const ob::State* s) {
      return inCorridor(s->as<ob::RealVectorStateSpace::StateType>()->values, dimension);
    };
  };
  spec.bound = euclideanBound(dimension);
  spec.resolution = kResolution;
  return spec;
}

}  // namespace

Problem makeHypercube(int dimension, const BuiltinOptions& options) {
  Problem p;
  p.name = "builtin:hypercube-" + std::to_string(dimension);
  const auto n = static_cast<unsigned>(dimension);
  for (unsigned k = 2; k < n; ++k) p.levels.push_back(makeLevel(cubeLevel(k)));
  const BuiltinLevel full = cubeLevel(n);
  p.levels.push_back(makeLevel(full));
  p.start.assign(n, 0.0);
  p.goal.assign(n, 1.0);
  for (unsigned i = 0; i < n; ++i) p.coordinateNames.push_back("q" + std::to_string(i));
  p.epsilon = kEpsilon;
  p.delta = options.delta;  // no disk/sphere level: unused
  p.certify = makeBuiltinCertifier(full, kCertifyHypercube);
  return p;
}

}  // namespace qmp::problem::detail
