// Internal to src/problem/: the hypercube's free space and its exact checks.
//
// The free space of builtin:hypercube-N is the union of the N closed boxes
//   B_k = [1-w, 1]^k x [0, 1] x [0, w]^(N-k-1),  k = 0..N-1
// (the robot has passed corners 0..k-1 and moves along axis k). A straight
// segment a + t (b - a), t in [0, 1], meets each box in one interval of t,
// so the segment is free iff those N intervals cover [0, 1]. The intervals
// of all boxes come from prefix and suffix intersections of per-coordinate
// intervals, so one segment costs O(N), whatever its length.
#pragma once

#include <cstddef>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>

#include "qmp/problem/problem.h"

namespace qmp::problem::detail {

/// In [0,1]^n (with OMPL's bounds tolerance) and in the corridor of width w.
bool inHypercubeCorridor(const double* s, unsigned n, double w);

/// The exact verdict on a segment.
struct CorridorSegment {
  bool valid{false};
  /// The segment is free on [0, freeUntil] (fractions of its length); -1
  /// when its start is not free. freeUntil >= 1 iff valid.
  double freeUntil{-1.0};
  std::size_t boxes{0};  ///< boxes whose interval was computed
};

/// Decides exactly (up to the rounding of the interval ends, about 1e-15 of
/// the segment) whether every point of the segment a -> b is free, for
/// 0 < w < 0.5. Allocates nothing once a thread has checked a segment of
/// this dimension.
CorridorSegment checkCorridorSegment(const double* a, const double* b, unsigned n, double w);

/// inHypercubeCorridor on the first n coordinates of a RealVectorStateSpace.
class CorridorValidityChecker : public ompl::base::StateValidityChecker {
 public:
  CorridorValidityChecker(const ompl::base::SpaceInformationPtr& si, double width);
  bool isValid(const ompl::base::State* state) const override;

 private:
  unsigned n_;
  double width_;
};

/// Exact motion checks with checkCorridorSegment. A blocked motion reports
/// as its last valid state the last state before the first collision on a
/// grid of `step` (the spacing a sampling validator would use), so that the
/// planners grow edges as they would with one.
class CorridorMotionValidator : public ompl::base::MotionValidator {
 public:
  CorridorMotionValidator(const ompl::base::SpaceInformationPtr& si, double width, double step);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  unsigned n_;
  double width_;
  double step_;
};

/// Certifies a path of R^n exactly: state 0 and every segment with
/// checkCorridorSegment. The certificate's resolution is 0 (exact); its
/// `checks` counts the state check and the box intervals computed.
Certifier makeCorridorCertifier(unsigned n, double w);

}  // namespace qmp::problem::detail
