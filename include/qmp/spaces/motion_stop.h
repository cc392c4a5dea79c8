/// @file
/// @brief Stop requests that long motion checks look at while they run.
///
/// A planner looks at its termination condition between motion checks, but
/// one check of a long motion (bounds of 1e5 m, a resolution of 1e-5 m)
/// can take seconds by itself. A motion validator that owns a MotionStop
/// (one that implements StoppableChecks) asks it, before the first state of
/// a motion of more than kPollInterval states and then every kPollInterval
/// states, whether to stop; once told so it reports the motion invalid at
/// once (a motion it has not checked to the end is never reported valid).
///
/// Whoever runs checks arms the MotionStop with a condition for the life of
/// a StopScope: QMP with its termination condition, the problem layer with
/// the query's time limit, a certifier with its stop. Several scopes may be
/// armed at once, from several threads (OMPL's ParallelPlan runs two
/// planners on one SpaceInformation): a stop is requested while any of
/// their conditions holds. A MotionStop holds kSlots conditions; a scope
/// beyond that arms nothing (its checks then stop only between motions).
///
/// The planner layer sees this header only: it reaches the MotionStop
/// through SpaceInformation::getMotionValidator() and StoppableChecks, and
/// needs nothing of collision/.
///
/// Threads: requested() may be called from any number of threads, and
/// scopes armed and disarmed from any thread, at the same time. Disarming
/// waits until no thread is inside requested() (a few condition calls), so
/// that a condition never runs after its scope is gone. requested()
/// allocates nothing and takes no lock.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <utility>
#include <vector>

#include <ompl/base/SpaceInformation.h>

namespace qmp::spaces {

class MotionStop {
 public:
  /// Interpolated states between two looks at the stop (about 64
  /// collision checks: microseconds to a millisecond).
  static constexpr unsigned kPollInterval = 64;
  /// Conditions armed at once, at most.
  static constexpr std::size_t kSlots = 8;

  MotionStop() = default;
  MotionStop(const MotionStop&) = delete;
  MotionStop& operator=(const MotionStop&) = delete;

  /// True while a condition armed by a scope holds.
  bool requested() const;
  /// Conditions armed now.
  std::size_t armed() const { return armed_.load(std::memory_order_relaxed); }
  /// Calls of requested() so far, for tests that count polls.
  std::size_t polls() const { return polls_.load(std::memory_order_relaxed); }

 private:
  friend class StopScope;
  using Condition = std::function<bool()>;
  /// The slot taken, or kSlots if all are taken.
  std::size_t arm(const Condition* condition);
  void disarm(std::size_t slot);

  std::array<std::atomic<const Condition*>, kSlots> slots_{};
  std::atomic<std::size_t> armed_{0};
  mutable std::atomic<unsigned> readers_{0};
  mutable std::atomic<std::size_t> polls_{0};
};

/// Implemented by motion validators that look at a MotionStop in long motions.
class StoppableChecks {
 public:
  virtual MotionStop& motionStop() const = 0;

 protected:
  ~StoppableChecks() = default;
};

/// The MotionStop of `si`'s motion validator, or null if it has none.
MotionStop* motionStopOf(const ompl::base::SpaceInformation& si);

/// Arms MotionStops with one condition until destroyed. The condition is
/// called from the threads that check motions, so it must be thread-safe
/// and cheap (a clock read, an atomic load); it is copied into the scope.
class StopScope {
 public:
  using Condition = std::function<bool()>;

  /// The MotionStops of `spaces` (each once; null spaces and those without
  /// one are skipped). An empty condition arms nothing.
  StopScope(const std::vector<ompl::base::SpaceInformationPtr>& spaces, Condition condition);
  StopScope(std::initializer_list<ompl::base::SpaceInformationPtr> spaces, Condition condition)
      : StopScope(std::vector<ompl::base::SpaceInformationPtr>(spaces), std::move(condition)) {}
  StopScope(MotionStop* stop, Condition condition);
  ~StopScope();
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;

  /// MotionStops armed by this scope.
  std::size_t size() const { return armed_.size(); }

 private:
  void add(MotionStop* stop);

  Condition condition_;
  std::vector<std::pair<MotionStop*, std::size_t>> armed_;
};

}  // namespace qmp::spaces
