/// @file
/// @brief OMPL's PRM and LazyPRM, able to drop a roadmap edge of their last
/// solution (planners::SegmentRejecting). The planning is OMPL's.
///
/// A PRM asked again after its path failed certification would otherwise
/// find the same shortest path on the same roadmap at once: the edge that
/// failed must leave the roadmap, as an edge that fails QMP's certificate
/// leaves QMP's. Both are called between solve() calls only.
#pragma once

#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>

#include "qmp/planners/segment_rejecting.h"

namespace qmp::problem::detail {

class RejectingPRM : public ompl::geometric::PRM, public planners::SegmentRejecting {
 public:
  explicit RejectingPRM(const ompl::base::SpaceInformationPtr& si) : ompl::geometric::PRM(si) {}

  /// Removes the edges between the roadmap vertices at the segment's ends
  /// and recomputes the connected components (PRM keeps them incrementally,
  /// in a union-find that cannot split).
  bool rejectSolutionSegment(const ompl::geometric::PathGeometric& path,
                             std::size_t segment) override;
};

class RejectingLazyPRM : public ompl::geometric::LazyPRM, public planners::SegmentRejecting {
 public:
  explicit RejectingLazyPRM(const ompl::base::SpaceInformationPtr& si)
      : ompl::geometric::LazyPRM(si) {}

  /// Removes the edge as LazyPRM removes an edge that fails its own lazy
  /// check: the component of one end is relabelled.
  bool rejectSolutionSegment(const ompl::geometric::PathGeometric& path,
                             std::size_t segment) override;
};

}  // namespace qmp::problem::detail
