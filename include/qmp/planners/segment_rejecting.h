/// @file
/// @brief A planner that can drop a motion of its last solution from what it
/// has built, so that its next solve() searches on without that motion.
///
/// Used when a path is checked outside the planner (certified at a finer
/// resolution) and a segment fails: the planner keeps its roadmap or tree,
/// minus that motion, and is asked again.
#pragma once

#include <cstddef>

#include <ompl/geometric/PathGeometric.h>

namespace qmp::planners {

class SegmentRejecting {
 public:
  virtual ~SegmentRejecting() = default;

  /// `path` is the planner's last exact solution (as it was handed to the
  /// problem definition) and the motion from state `segment` to state
  /// `segment + 1` failed a check made outside the planner. Returns true if
  /// that motion left the planner's data (then no later solution of this
  /// planner contains it unless the planner adds it anew), false if the
  /// planner does not hold it.
  virtual bool rejectSolutionSegment(const ompl::geometric::PathGeometric& path,
                                     std::size_t segment) = 0;

 protected:
  SegmentRejecting() = default;
  SegmentRejecting(const SegmentRejecting&) = default;
  SegmentRejecting& operator=(const SegmentRejecting&) = default;
};

}  // namespace qmp::planners
