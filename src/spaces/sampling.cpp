#include "qmp/spaces/sampling.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

#include "qmp/error.h"
#include "qmp/spaces/quotient_space.h"

namespace qmp::spaces {
namespace {

namespace ob = ompl::base;
using RealState = ob::RealVectorStateSpace::StateType;
using SO2State = ob::SO2StateSpace::StateType;
using SO3State = ob::SO3StateSpace::StateType;

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void unsupported(const ob::StateSpace& space, const char* what) {
  throw InputError(std::string(what) + ": unsupported state space " + describeSpace(space) + " ('" +
                   space.getName() +
                   "'); supported are RealVector, SO2, SO3, SE2, SE3 and compounds of them");
}

/// Calls leaf(space, state) for every non-compound subspace, depth first. SE2
/// and SE3 are compounds of a RealVector and a rotation, so they need no case
/// of their own. `state` may be null for walks that only read the space.
template <typename State, typename Leaf>
void forEachLeaf(const ob::StateSpace& space, State* state, Leaf& leaf) {
  if (!space.isCompound()) {
    leaf(space, state);
    return;
  }
  const auto* compound = space.as<ob::CompoundStateSpace>();
  for (unsigned i = 0; i < compound->getSubspaceCount(); ++i) {
    State* component =
        state == nullptr ? nullptr : state->template as<ob::CompoundState>()->components[i];
    forEachLeaf(*compound->getSubspace(i), component, leaf);
  }
}

bool isRealVector(const ob::StateSpace& s) { return s.getType() == ob::STATE_SPACE_REAL_VECTOR; }
bool isSO2(const ob::StateSpace& s) { return s.getType() == ob::STATE_SPACE_SO2; }
bool isSO3(const ob::StateSpace& s) { return s.getType() == ob::STATE_SPACE_SO3; }

/// q <- (rotation of `angle` about unit axis a) * q, in OMPL's (x, y, z, w) order.
void rotateQuaternion(SO3State& q, const double a[3], double angle) {
  const double s = std::sin(0.5 * angle);
  const double w1 = std::cos(0.5 * angle), x1 = a[0] * s, y1 = a[1] * s, z1 = a[2] * s;
  const double w2 = q.w, x2 = q.x, y2 = q.y, z2 = q.z;
  q.w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2;
  q.x = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2;
  q.y = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2;
  q.z = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2;
}

void uniformAxis(ompl::RNG& rng, double a[3]) {
  for (;;) {
    a[0] = rng.gaussian01();
    a[1] = rng.gaussian01();
    a[2] = rng.gaussian01();
    const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (norm > 1e-12) {
      a[0] /= norm;
      a[1] /= norm;
      a[2] /= norm;
      return;
    }
  }
}

}  // namespace

void sampleUniform(const ob::StateSpace& space, ompl::RNG& rng, ob::State* out) {
  auto leaf = [&rng](const ob::StateSpace& s, ob::State* x) {
    if (isRealVector(s)) {
      const auto& bounds = s.as<ob::RealVectorStateSpace>()->getBounds();
      double* v = x->as<RealState>()->values;
      const unsigned n = s.getDimension();
      for (unsigned i = 0; i < n; ++i) v[i] = rng.uniformReal(bounds.low[i], bounds.high[i]);
    } else if (isSO2(s)) {
      x->as<SO2State>()->value = rng.uniformReal(-kPi, kPi);
    } else if (isSO3(s)) {
      auto* q = x->as<SO3State>();
      double value[4];
      rng.quaternion(value);
      q->x = value[0];
      q->y = value[1];
      q->z = value[2];
      q->w = value[3];
    } else {
      unsupported(s, "sampleUniform");
    }
  };
  forEachLeaf(space, out, leaf);
}

void perturbInBall(const ob::StateSpace& space, ompl::RNG& rng, double radius, ob::State* state) {
  if (!(radius >= 0.0)) throw std::invalid_argument("perturbInBall: radius must be >= 0");

  // All real-vector coordinates (including SE2/SE3 translations) move as one
  // point uniform in the n-ball: Gaussian direction, radius * u^(1/n). The
  // norm is needed before the first coordinate moves. Up to kKept Gaussians
  // are kept on the stack; beyond that a copy of the RNG (a few kilobytes)
  // replays the same Gaussians. Either way `rng` draws the same numbers.
  constexpr unsigned kKept = 64;
  double kept[kKept];
  unsigned n = 0;
  auto count = [&](const ob::StateSpace& s, const ob::State*) {
    if (isRealVector(s)) {
      n += s.getDimension();
    } else if (!isSO2(s) && !isSO3(s)) {
      unsupported(s, "perturbInBall");
    }
  };
  forEachLeaf(space, static_cast<const ob::State*>(nullptr), count);
  const double u = rng.uniform01();
  const bool keep = n <= kKept;
  double squaredNorm = 0.0;
  if (keep) {
    for (unsigned i = 0; i < n; ++i) {
      kept[i] = rng.gaussian01();
      squaredNorm += kept[i] * kept[i];
    }
  } else {
    ompl::RNG replay = rng;
    for (unsigned i = 0; i < n; ++i) {
      const double g = replay.gaussian01();
      squaredNorm += g * g;
    }
  }

  const double scale =
      (n > 0 && squaredNorm > 0.0) ? radius * std::pow(u, 1.0 / n) / std::sqrt(squaredNorm) : 0.0;
  unsigned next = 0;
  auto move = [&](const ob::StateSpace& s, ob::State* x) {
    if (isRealVector(s)) {
      double* v = x->as<RealState>()->values;
      const unsigned dim = s.getDimension();
      for (unsigned i = 0; i < dim; ++i, ++next)
        v[i] += scale * (keep ? kept[next] : rng.gaussian01());
    }
  };
  forEachLeaf(space, state, move);

  auto rotate = [&](const ob::StateSpace& s, ob::State* x) {
    if (isSO2(s)) {
      x->as<SO2State>()->value += rng.uniformReal(-radius, radius);
    } else if (isSO3(s)) {
      double axis[3];
      uniformAxis(rng, axis);
      rotateQuaternion(*x->as<SO3State>(), axis, rng.uniformReal(0.0, radius));
    }
  };
  forEachLeaf(space, state, rotate);

  space.enforceBounds(state);
}

}  // namespace qmp::spaces
