// The restriction of level k over the lower solution path p_{k-1}: the
// states of M_k whose projection lies on (or, thickened, near) p_{k-1}.
// Beyond the paper, which only samples it (heuristic (a), path bias): a
// bidirectional RRT (RRT-Connect) searches this space of dimension
// 1 + dim(fibre) from q^I_k and q^G_k. When p_{k-1} is not spurious, a
// feasible section over it is found in far fewer checks than the roadmap
// needs to cover M_k; when it is, the roadmap goes on as in the paper.
// Private to planners/.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/spaces/owned_state.h"
#include "qmp/spaces/quotient_space.h"

namespace qmp::planners {

class PathRestriction {
 public:
  /// Writes the base state at arc-length fraction s in [0, 1] of p_{k-1}.
  using BaseAt = std::function<void(double s, ompl::base::State* base)>;

  PathRestriction(ompl::base::SpaceInformationPtr si, ompl::base::SpaceInformationPtr lowerSi,
                  const spaces::QuotientSpace& quotient, ompl::RNG& rng);
  ~PathRestriction();

  /// Starts over (for a new p_{k-1}) with the trees rooted at `start` and
  /// `goal`, states of M_k. The node storage is kept for reuse.
  void reset(const ompl::base::State* start, const ompl::base::State* goal);
  bool active() const { return count_ > 0; }
  /// Drops both trees (a new query); reset() starts the search again.
  void clear();
  /// For a new p_{k-1}, instead of reset(): keeps both trees, whose states
  /// are valid in M_k whatever the path, and restarts the iteration count,
  /// the work and the reaches, so that the tube and the share start over
  /// on the new path. The kept nodes' path parameters refer to the old
  /// path; they only seed the parameters of nodes grown from them.
  void rebase();

  /// One iteration of RRT-Connect: a sample of the restriction (base at a
  /// uniform s, moved uniformly within `tube` of it, fibre uniform), an
  /// extension of one tree towards it by at most `range`, and a greedy
  /// connection of the other tree, which steps on from its newest node (as
  /// RRT-Connect's CONNECT is usually written). With probability `approximateNN`
  /// a nearest-node query is answered by OMPL's NearestNeighborsSqrtApprox
  /// (the nearest of about sqrt(n) of the tree's nodes) instead of
  /// exactly. True once the trees meet.
  bool iterate(const BaseAt& baseAt, double tube, double range, double approximateNN = 0.0);

  /// After iterate() returned true: the states strictly between start and
  /// goal, in order, with their path parameter s.
  void solution(std::vector<const ompl::base::State*>& states, std::vector<double>& s) const;

  std::size_t nodes() const { return count_; }
  /// How far along p_{k-1} each tree got: the largest s of the start tree
  /// and the smallest s of the goal tree. Between them lies the part of
  /// p_{k-1} where no section has been found.
  double startReach() const { return reach_[0]; }
  double goalReach() const { return reach_[1]; }
  /// Iterations since the last reset.
  std::size_t iterations() const { return iterations_; }
  /// Collision-check work since the last reset: one per state checked
  /// (the base in the lower space included) plus validSegmentCount per
  /// motion checked.
  double work() const { return work_; }

 private:
  enum class Extension { Trapped, Advanced, Reached };
  static constexpr std::size_t kQuery = static_cast<std::size_t>(-1);

  ompl::base::SpaceInformationPtr si_, lowerSi_;
  const spaces::QuotientSpace& quotient_;
  ompl::RNG& rng_;
  std::vector<spaces::OwnedState> states_;  // node storage, reused across resets
  std::vector<std::size_t> parent_;
  std::vector<double> s_;
  std::size_t count_{0};
  std::shared_ptr<ompl::NearestNeighbors<std::size_t>> trees_[2];        // exact (GNAT)
  std::shared_ptr<ompl::NearestNeighbors<std::size_t>> approxTrees_[2];  // the same nodes
  double approximateNN_{0.0};
  double range_{0.0};
  double reach_[2]{0.0, 1.0};
  std::size_t iterations_{0};
  double work_{0.0};
  int grow_{0};                      // the tree that extends next
  std::size_t meetA_{0}, meetB_{0};  // the two nodes that met (start tree, goal tree)
  const ompl::base::State* query_{nullptr};
  spaces::OwnedState qRand_, qNew_, base_, fibre_;

  const ompl::base::State* state(std::size_t i) const {
    return i == kQuery ? query_ : states_[i].get();
  }
  std::size_t addNode(const ompl::base::State* q, std::size_t parent, double s, int tree);
  /// Extends `tree` towards `target` from node `from`, or from the
  /// tree's nearest node if `from` is kQuery.
  Extension extend(int tree, const ompl::base::State* target, double sTarget, std::size_t& added,
                   std::size_t from = kQuery);
};

}  // namespace qmp::planners
