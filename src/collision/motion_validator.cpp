#include "qmp/collision/motion_validator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "qmp/error.h"
#include "qmp/spaces/owned_state.h"

namespace qmp::collision {

namespace {

/// Smallest power of two >= n (n >= 1).
unsigned ceilPowerOfTwo(unsigned n) {
  unsigned p = 1;
  while (p < n) p <<= 1;
  return p;
}

}  // namespace

DisplacementMotionValidator::DisplacementMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                                         DisplacementBound bound, double resolution)
    : ompl::base::MotionValidator(si), bound_(std::move(bound)), resolution_(resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    std::ostringstream msg;
    msg << "motion validator: resolution must be a positive number of metres, got " << resolution;
    throw InputError(msg.str());
  }
  if (!bound_) throw InputError("motion validator: no displacement bound given");
}

unsigned DisplacementMotionValidator::steps(const ompl::base::State* s1,
                                            const ompl::base::State* s2) const {
  const double d = bound_(s1, s2);
  if (!(d > 0.0)) return 1;  // also catches NaN: check the end state only
  const double n = std::ceil(d / resolution_);
  // A motion so long that it needs more steps than fit is clamped; the
  // planners never propose one (their range is a fraction of the space).
  constexpr double kMaxSteps = static_cast<double>(std::numeric_limits<unsigned>::max() / 4);
  return static_cast<unsigned>(std::min(std::max(n, 1.0), kMaxSteps));
}

// One scratch state is allocated per call (and only when the motion has
// intermediate states), not kept as a mutable member: OMPL requires motion
// validators to be thread safe (parallel planners share one), and the one
// allocation costs little next to n collision checks. The valid_/invalid_
// counters are updated without synchronisation, exactly as OMPL's own
// DiscreteMotionValidator does.
bool DisplacementMotionValidator::checkMotion(const ompl::base::State* s1,
                                              const ompl::base::State* s2) const {
  if (!si_->isValid(s2)) {
    ++invalid_;
    return false;
  }
  const unsigned n = steps(s1, s2);
  bool result = true;
  if (n > 1) {
    const ompl::base::StateSpacePtr& space = si_->getStateSpace();
    spaces::OwnedState scratch(*space);
    // Bisection order without a queue: the odd multiples of each stride, from
    // the coarsest stride down, visit every index 1..n-1 exactly once and test
    // far-apart states first, where an obstacle is most likely found early.
    for (unsigned stride = ceilPowerOfTwo(n) / 2; stride >= 1 && result; stride /= 2) {
      for (unsigned i = stride; i < n; i += 2 * stride) {
        space->interpolate(s1, s2, static_cast<double>(i) / n, scratch.get());
        if (!si_->isValid(scratch.get())) {
          result = false;
          break;
        }
      }
    }
  }
  if (result)
    ++valid_;
  else
    ++invalid_;
  return result;
}

bool DisplacementMotionValidator::checkMotion(
    const ompl::base::State* s1, const ompl::base::State* s2,
    std::pair<ompl::base::State*, double>& lastValid) const {
  const ompl::base::StateSpacePtr& space = si_->getStateSpace();
  const unsigned n = steps(s1, s2);
  // The last valid state is defined in forward order, so scan forward.
  bool result = true;
  unsigned firstInvalid = n;  // index of the first invalid state, n = s2
  if (n > 1) {
    spaces::OwnedState scratch(*space);
    for (unsigned i = 1; i < n; ++i) {
      space->interpolate(s1, s2, static_cast<double>(i) / n, scratch.get());
      if (!si_->isValid(scratch.get())) {
        result = false;
        firstInvalid = i;
        break;
      }
    }
  }
  if (result && !si_->isValid(s2)) result = false;  // firstInvalid stays n
  if (!result) {
    lastValid.second = static_cast<double>(firstInvalid - 1) / n;
    if (lastValid.first != nullptr) space->interpolate(s1, s2, lastValid.second, lastValid.first);
    ++invalid_;
  } else {
    ++valid_;
  }
  return result;
}

}  // namespace qmp::collision
