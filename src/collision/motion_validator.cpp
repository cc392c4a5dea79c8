#include "qmp/collision/motion_validator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "qmp/error.h"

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
    : ompl::base::MotionValidator(si),
      bound_(std::move(bound)),
      resolution_(resolution),
      scratch_([space = si->getStateSpace()] {
        Scratch s;
        s.space = space;
        s.state = spaces::OwnedState(*space);
        return s;
      }) {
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
  if (!(d > 0.0)) return 1;                     // also catches NaN: check the end state only
  const double n = std::ceil(d / resolution_);  // may be +inf
  constexpr double kOver = static_cast<double>(kMaxChecksPerMotion) + 1.0;
  return static_cast<unsigned>(std::min(std::max(n, 1.0), kOver));
}

// OMPL's own validators increment valid_ and invalid_ without
// synchronisation; here the increments are atomic (GCC and Clang builtins,
// which ThreadSanitizer understands), so parallel planners race on nothing.
void DisplacementMotionValidator::count(bool valid) const {
  __atomic_fetch_add(valid ? &valid_ : &invalid_, 1u, __ATOMIC_RELAXED);
}

bool DisplacementMotionValidator::checkMotion(const ompl::base::State* s1,
                                              const ompl::base::State* s2) const {
  const unsigned n = steps(s1, s2);
  // A long motion looks at the stop before its first check.
  const bool stopped = n > spaces::MotionStop::kPollInterval && stop_->requested();
  if (n > kMaxChecksPerMotion || stopped || !si_->isValid(s2)) {
    count(false);
    return false;
  }
  const bool result = n <= 1 || checkBetween(s1, s2, n);
  count(result);
  return result;
}

bool DisplacementMotionValidator::checkBetween(const ompl::base::State* s1,
                                               const ompl::base::State* s2, unsigned n) const {
  const ompl::base::StateSpace& space = *si_->getStateSpace();
  ompl::base::State* scratch = scratch_.local().state.get();
  constexpr unsigned kPoll = spaces::MotionStop::kPollInterval;
  const bool poll = n > kPoll;
  unsigned sincePoll = 1;  // s2, checked since the first look
  // Bisection order without a queue: the odd multiples of each stride, from
  // the coarsest stride down, visit every index 1..n-1 exactly once and test
  // far-apart states first, where an obstacle is most likely found early.
  for (unsigned stride = ceilPowerOfTwo(n) / 2; stride >= 1; stride /= 2) {
    for (unsigned i = stride; i < n; i += 2 * stride) {
      if (poll && ++sincePoll == kPoll) {
        sincePoll = 0;
        if (stop_->requested()) return false;
      }
      space.interpolate(s1, s2, static_cast<double>(i) / n, scratch);
      if (!si_->isValid(scratch)) return false;
    }
  }
  return true;
}

bool DisplacementMotionValidator::checkMotion(
    const ompl::base::State* s1, const ompl::base::State* s2,
    std::pair<ompl::base::State*, double>& lastValid) const {
  const ompl::base::StateSpace& space = *si_->getStateSpace();
  const unsigned n = steps(s1, s2);
  const bool over = n > kMaxChecksPerMotion;
  // Over the cap, the steps keep their spacing (one resolution of
  // displacement), so the states checked are the first kMaxChecksPerMotion.
  const double denominator = over ? std::ceil(bound_(s1, s2) / resolution_) : n;
  // (A denominator of +inf, from an absurd bound, leaves s1 as the answer.)
  const unsigned last = !over ? n : std::isfinite(denominator) ? kMaxChecksPerMotion + 1 : 1;
  // The last valid state is defined in forward order, so scan forward.
  bool result = !over;
  unsigned firstInvalid = last;  // index of the first invalid state (n: s2)
  if (last > 1) {
    ompl::base::State* scratch = scratch_.local().state.get();
    constexpr unsigned kPoll = spaces::MotionStop::kPollInterval;
    const bool poll = last > kPoll;
    unsigned sincePoll = kPoll - 1;  // a long motion looks before its first check
    for (unsigned i = 1; i < last; ++i) {
      if (poll && ++sincePoll == kPoll) {
        sincePoll = 0;
        if (stop_->requested()) {  // valid up to the state before i
          result = false;
          firstInvalid = i;
          break;
        }
      }
      space.interpolate(s1, s2, static_cast<double>(i) / denominator, scratch);
      if (!si_->isValid(scratch)) {
        result = false;
        firstInvalid = i;
        break;
      }
    }
  }
  if (result && !si_->isValid(s2)) result = false;  // firstInvalid stays n
  if (!result) {
    lastValid.second = static_cast<double>(firstInvalid - 1) / denominator;
    if (lastValid.first != nullptr) space.interpolate(s1, s2, lastValid.second, lastValid.first);
  }
  count(result);
  return result;
}

}  // namespace qmp::collision
