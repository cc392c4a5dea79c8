#include "hypercube_corridor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "qmp/problem/certify.h"

namespace qmp::problem::detail {

namespace ob = ompl::base;

namespace {

// OMPL's RealVectorStateSpace::satisfiesBounds accepts values up to one
// machine epsilon outside the bounds; so does the corridor test.
constexpr double kBoundsSlack = std::numeric_limits<double>::epsilon();
constexpr double kLow = 0.0 - kBoundsSlack;
constexpr double kHigh = 1.0 + kBoundsSlack;

/// A closed interval of segment fractions; empty when lo > hi.
struct Interval {
  double lo, hi;
  bool empty() const { return lo > hi; }
};

constexpr Interval kWhole{0.0, 1.0};
constexpr Interval kEmpty{1.0, 0.0};

Interval meet(const Interval& x, const Interval& y) {
  return {std::max(x.lo, y.lo), std::min(x.hi, y.hi)};
}

/// {t in [0, 1] : a + t (b - a) <= c}; the test at the ends decides the
/// easy cases without a division (the set is an interval containing t = 0
/// iff a <= c, and t = 1 iff b <= c).
Interval atMost(double a, double b, double c) {
  const bool first = a <= c, last = b <= c;
  if (first && last) return kWhole;
  if (!first && !last) return kEmpty;
  const double t = (c - a) / (b - a);
  return first ? Interval{0.0, std::min(t, 1.0)} : Interval{std::max(t, 0.0), 1.0};
}

/// {t in [0, 1] : a + t (b - a) >= c}.
Interval atLeast(double a, double b, double c) {
  const bool first = a >= c, last = b >= c;
  if (first && last) return kWhole;
  if (!first && !last) return kEmpty;
  const double t = (c - a) / (b - a);
  return first ? Interval{0.0, std::min(t, 1.0)} : Interval{std::max(t, 0.0), 1.0};
}

const double* values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

}  // namespace

bool inHypercubeCorridor(const double* s, unsigned n, double w) {
  long k = -1;  // the highest coordinate above w
  for (unsigned i = 0; i < n; ++i) {
    const double v = s[i];
    if (!(v >= kLow && v <= kHigh)) return false;  // also rejects NaN
    if (v > w) k = i;
  }
  for (long i = 0; i < k; ++i)
    if (s[i] < 1.0 - w) return false;
  return true;
}

// Every interval below contains t = 0 iff the comparison of the point test
// holds at a, and t = 1 iff it holds at b (atMost/atLeast decide the ends
// by comparing a and b, not by dividing), so the segment's verdict at its
// ends is the point test's.
//
// With L_i = {t : p_i(t) <= w} and H_i = {t : p_i(t) >= 1 - w}, box k's
// interval is (H_0 ∩ ... ∩ H_{k-1}) ∩ (L_{k+1} ∩ ... ∩ L_{n-1}) ∩ inBounds.
// If m is the first coordinate below 1 - w at either end, L_{m-1} is empty
// (both ends >= 1 - w > w), so boxes k < m - 1 are empty; if M is the last
// coordinate above w at either end, H_{M+1} is empty, so boxes k > M + 1
// are. Two scans from the ends find m and M; only boxes m - 1 .. M + 1 remain.
CorridorSegment checkCorridorSegment(const double* a, const double* b, unsigned n, double w) {
  CorridorSegment out;
  // m: the first coordinate not >= 1 - w (and in bounds) at both ends; M:
  // the last one not <= w (and in bounds) at both ends. Coordinates below m
  // and above M are then in bounds; those between are checked here.
  unsigned m = 0;
  while (m < n && a[m] >= 1.0 - w && b[m] >= 1.0 - w && a[m] <= kHigh && b[m] <= kHigh) ++m;
  long last = static_cast<long>(n) - 1;  // M
  while (last >= 0 && a[last] <= w && b[last] <= w && a[last] >= kLow && b[last] >= kLow) --last;
  Interval inBounds = kWhole;
  for (long i = m; i <= last; ++i) {
    if (std::isnan(a[i]) || std::isnan(b[i])) return out;
    inBounds = meet(inBounds, meet(atLeast(a[i], b[i], kLow), atMost(a[i], b[i], kHigh)));
  }
  if (inBounds.empty()) return out;
  const unsigned first = m > 0 ? m - 1 : 0;
  const unsigned end = static_cast<unsigned>(std::min<long>(last + 2, n));  // one past the last box
  if (first >= end) return out;
  // suffix[k - first]: L_{k+1} ∩ ... ∩ L_{n-1}, all of [0, 1] above M.
  thread_local std::vector<Interval> suffix, found;
  suffix.resize(end - first);
  Interval low = kWhole;
  for (unsigned k = end; k-- > first;) {
    suffix[k - first] = low;
    if (!low.empty()) low = meet(low, atMost(a[k], b[k], w));
  }
  found.clear();
  Interval high = inBounds;  // H_0 ∩ ... ∩ H_{first-1} is all of [0, 1]
  for (unsigned k = first; k < end && !high.empty(); ++k) {
    ++out.boxes;
    const Interval box = meet(high, suffix[k - first]);
    if (!box.empty()) found.push_back(box);
    high = meet(high, atLeast(a[k], b[k], 1.0 - w));
  }
  std::sort(found.begin(), found.end(),
            [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  if (found.empty() || found.front().lo > 0.0) return out;  // a is not free
  double reach = 0.0;
  for (const Interval& box : found) {
    if (box.lo > reach) break;
    reach = std::max(reach, box.hi);
  }
  out.valid = reach >= 1.0;
  out.freeUntil = std::min(reach, 1.0);
  return out;
}

CorridorValidityChecker::CorridorValidityChecker(const ob::SpaceInformationPtr& si, double width)
    : ob::StateValidityChecker(si), n_(si->getStateDimension()), width_(width) {}

bool CorridorValidityChecker::isValid(const ob::State* state) const {
  return inHypercubeCorridor(values(state), n_, width_);
}

CorridorMotionValidator::CorridorMotionValidator(const ob::SpaceInformationPtr& si, double width,
                                                 double step)
    : ob::MotionValidator(si), n_(si->getStateDimension()), width_(width), step_(step) {}

bool CorridorMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool ok = checkCorridorSegment(values(s1), values(s2), n_, width_).valid;
  if (ok)
    ++valid_;
  else
    ++invalid_;
  return ok;
}

bool CorridorMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                          std::pair<ob::State*, double>& lastValid) const {
  const CorridorSegment verdict = checkCorridorSegment(values(s1), values(s2), n_, width_);
  if (verdict.valid) {
    ++valid_;
    return true;
  }
  ++invalid_;
  // The last grid state at or before freeUntil that passes the point test
  // (rounding may put the one exactly on the boundary outside).
  const double steps = std::max(1.0, std::ceil(si_->distance(s1, s2) / step_));
  double j = verdict.freeUntil < 0.0 ? 0.0 : std::floor(verdict.freeUntil * steps);
  j = std::min(j, steps - 1.0);  // never s2 itself: the motion to it is blocked
  const ob::StateSpacePtr& space = si_->getStateSpace();
  ob::State* scratch = lastValid.first != nullptr ? lastValid.first : si_->allocState();
  for (; j > 0.0; j -= 1.0) {
    space->interpolate(s1, s2, j / steps, scratch);
    if (inHypercubeCorridor(values(scratch), n_, width_)) break;
  }
  lastValid.second = j / steps;
  if (j == 0.0 && lastValid.first != nullptr) space->copyState(lastValid.first, s1);
  if (lastValid.first == nullptr) si_->freeState(scratch);
  return false;
}

Certifier makeCorridorCertifier(unsigned n, double w) {
  return Certifier::stoppable(
      [n, w](const ompl::geometric::PathGeometric& path, const Certifier::Stop& stop) {
        const auto& space = path.getSpaceInformation()->getStateSpace();
        if (space->getType() != ob::STATE_SPACE_REAL_VECTOR || space->getDimension() != n) {
          Certificate wrong;
          wrong.reason = "the path is not in the full robot's space";
          return wrong;
        }
        Certificate c = walkPath(
            path, stop,
            [&](const ob::State* state) { return inHypercubeCorridor(values(state), n, w); },
            [&](const ob::State* a, const ob::State* b, std::size_t& checks, std::string& failure) {
              const CorridorSegment s = checkCorridorSegment(values(a), values(b), n, w);
              checks += s.boxes;
              if (s.valid) return true;
              std::ostringstream msg;
              msg << "leaves the corridor after fraction " << std::max(0.0, s.freeUntil)
                  << " of its length";
              failure = msg.str();
              return false;
            });
        c.resolution = 0.0;  // exact
        return c;
      });
}

}  // namespace qmp::problem::detail
