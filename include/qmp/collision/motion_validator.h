/// @file
/// @brief Discrete motion validity with a resolution in metres.
///
/// The rule: a motion s1 -> s2 is checked at n + 1 evenly spaced states,
/// n = ceil(D(s1, s2) / resolution), where D is an upper bound on how far
/// any point of the robot moves between s1 and s2 (in metres, or in the
/// scene's units). If no robot point moves more than the thickness of the
/// robot's thinnest part between two checked states, the robot cannot pass
/// through an obstacle unseen; so the default resolution is derived from
/// the geometry by whoever builds the level.
///
/// The cap: a motion that would need more than kMaxChecksPerMotion steps is
/// too long to check at this resolution. checkMotion(s1, s2) reports it
/// invalid at once, without checking (never calling an unchecked motion
/// valid); the lastValid form checks its first kMaxChecksPerMotion steps and
/// reports the last valid one. So no single call runs unbounded, whatever
/// the states and the resolution. The problem layer rejects inputs whose
/// longest motion within the bounds would need more, so at a problem's
/// planning resolution the cap never changes an answer.
///
/// The stop: the validator owns a spaces::MotionStop (motion_stop.h) and
/// looks at it every MotionStop::kPollInterval states of a motion of more
/// states than that; once a stop is requested, the motion is reported
/// invalid (the lastValid form: valid up to the last state checked). So a
/// long motion ends within kPollInterval checks of the stop request.
///
/// Threads: safe to call from several threads at once if the validity
/// checker and the bound are. Each thread interpolates into a state of its
/// own (PerThread, allocated on the thread's first call). The motion
/// counters of ompl::base::MotionValidator are incremented atomically.
#pragma once

#include <functional>
#include <memory>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "qmp/collision/per_thread.h"
#include "qmp/spaces/motion_stop.h"
#include "qmp/spaces/owned_state.h"

namespace qmp::collision {

/// Upper bound on the displacement of any robot point between two states.
using DisplacementBound = std::function<double(const ompl::base::State*, const ompl::base::State*)>;

class DisplacementMotionValidator : public ompl::base::MotionValidator,
                                    public spaces::StoppableChecks {
 public:
  /// The most steps one motion is checked with (see the file comment).
  static constexpr unsigned kMaxChecksPerMotion = 1'000'000;

  DisplacementMotionValidator(const ompl::base::SpaceInformationPtr& si, DisplacementBound bound,
                              double resolution);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  spaces::MotionStop& motionStop() const override { return *stop_; }

  double resolution() const { return resolution_; }
  /// Number of intermediate steps the check of s1 -> s2 needs: at least 1,
  /// and kMaxChecksPerMotion + 1 for every motion over the cap.
  unsigned steps(const ompl::base::State* s1, const ompl::base::State* s2) const;

 private:
  /// One interpolation state per thread; holds its space, so it may outlive
  /// the validator (PerThread values live until their thread ends).
  struct Scratch {
    ompl::base::StateSpacePtr space;
    spaces::OwnedState state;
  };
  void count(bool valid) const;
  /// Checks the states i / n for i in 1..n-1, in bisection order; false if
  /// one is invalid or a stop is requested.
  bool checkBetween(const ompl::base::State* s1, const ompl::base::State* s2, unsigned n) const;

  DisplacementBound bound_;
  double resolution_;
  PerThread<Scratch> scratch_;
  const std::unique_ptr<spaces::MotionStop> stop_ = std::make_unique<spaces::MotionStop>();
};

}  // namespace qmp::collision
