// One level of QMP: the quotient-space roadmap Q_k of the paper,
// {q^I_k, q^G_k, C_k, M_k, G_k, p_k, V_k, Q_{k-1}}, with GrowQMP
// (Algorithm 5), the graph metric, the graph connect, and the lifting of
// the lower solution path. Private to planners/.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include "path_restriction.h"
#include "qmp/planners/graph_search.h"
#include "qmp/planners/qmp.h"
#include "qmp/planners/roadmap.h"
#include "qmp/spaces/owned_state.h"
#include "qmp/spaces/quotient_space.h"

namespace qmp::planners {

/// Counters that a progress thread may read while the planner runs.
struct AtomicStats {
  std::atomic<std::size_t> vertices{0}, edges{0};
};

class Level {
 public:
  /// The cost of a straight motion, for a path cost other than length.
  using MotionCost = std::function<double(const ompl::base::State*, const ompl::base::State*)>;

  Level(std::size_t index, ompl::base::SpaceInformationPtr si, Level* lower,
        const QMPSettings& settings, ompl::RNG& rng, AtomicStats& progress);

  /// Starts a query: adds the start and the goals (the projections of the
  /// full robot's) as vertices. On a roadmap kept from an earlier query
  /// they are connected to it as samples are.
  void beginQuery(const ompl::base::State* start,
                  const std::vector<const ompl::base::State*>& goals,
                  const ompl::base::PlannerTerminationCondition& ptc);
  /// Ends the query: forgets start, goals, p_k and the restriction search;
  /// the roadmap stays.
  void endQuery();

  /// V_k = |G_k| / (mu(C_k) L_{k-1}), and |G_1| / mu(M_1) on level 1;
  /// |G_k| counts the restriction search's iterations too.
  double density() const;

  /// One call of GrowPRM (level 1) or GrowQMP (level k > 1).
  void grow(const ompl::base::PlannerTerminationCondition& ptc);

  /// True once the start and a goal are in one component (union-find).
  bool connected() const;
  /// Recomputes p_k, the shortest path on G_k to the nearest goal (the
  /// cheapest, with a motion cost). Returns true if it is new or shorter
  /// (cheaper) than before.
  bool updatePath();
  /// Ranks paths by the sum of `cost` over their edges instead of by
  /// length (null: by length); the current path counts as new again.
  void setMotionCost(MotionCost cost);
  /// The current path counts as new at the next updatePath().
  void forgetPathCost();
  /// The lower level has a new (or shorter) solution path: restarts the
  /// search of its restriction and lifts it (if lift_path is on).
  void onNewLowerPath(const ompl::base::PlannerTerminationCondition& ptc);
  /// Lifts the lower level's solution path in the fibre orders (fibre
  /// first, fibre last, together, and on a real fibre one coordinate at a
  /// time), with side steps.
  void liftLowerPath(const ompl::base::PlannerTerminationCondition& ptc);
  /// Takes the path's edge `segment` out of G_k after a failed re-check.
  void rejectPathSegment(std::size_t segment);

  bool solved() const { return solved_; }
  void setSolved(bool s) { solved_ = s; }
  /// The star strategy of QMP*, from the full robot's first path on:
  /// PRM*'s k(n) neighbours, straight edges that are whole motions or
  /// nothing, no restriction search once solved.
  void setOptimal(bool optimal) { optimal_ = optimal; }
  const std::vector<VertexId>& path() const { return pathVertices_; }
  VertexId start() const { return start_; }
  const std::vector<VertexId>& goals() const { return goals_; }
  double pathLength() const { return pathLength_; }
  /// p_k's length, or its cost under the motion cost if one is set.
  double pathCost() const { return pathCost_; }
  const Roadmap& graph() const { return graph_; }
  const ompl::base::SpaceInformationPtr& si() const { return si_; }
  const spaces::QuotientSpace& quotient() const { return quotient_; }
  std::size_t index() const { return index_; }
  LevelStats stats() const;
  /// Growth calls since the last path update, for the refresh policy.
  std::size_t growsSincePathUpdate() const { return growsSincePath_; }

 private:
  std::size_t index_;
  ompl::base::SpaceInformationPtr si_;
  spaces::QuotientSpace quotient_;
  Level* lower_;
  const QMPSettings& settings_;
  ompl::RNG& rng_;
  AtomicStats& progress_;
  bool optimal_{false};
  MotionCost motionCost_;
  std::vector<double> edgeCosts_;  // by EdgeId, under motionCost_, filled as edges come

  Roadmap graph_;
  std::shared_ptr<ompl::NearestNeighbors<VertexId>> nn_;
  std::vector<VertexId> pendingNN_;  // added to the graph, not yet to nn_
  GraphSearch lowerSearch_;          // on G_{k-1}
  GraphSearch selfSearch_;           // on G_k
  VertexId start_{kNone};
  std::vector<VertexId> goals_;
  std::size_t pathGoal_{0};         // index in goals_ of p_k's end
  std::size_t restrictionGoal_{0};  // index in goals_ of the restriction's goal tree
  bool solved_{false};

  std::vector<VertexId> pathVertices_;
  std::vector<EdgeId> pathEdges_;
  std::vector<double> pathPrefix_;  // cumulative length at each path vertex
  double pathLength_{0.0};
  double pathCost_{0.0};
  std::size_t pathSamples_{0};  // samples drawn from the lower path
  std::size_t growsSincePath_{0};

  bool plainRealVector_{false};  // the space is a RealVectorStateSpace (or BodyPointSpace)
  LevelStats stats_;
  std::unique_ptr<PathRestriction> restriction_;  // levels k > 1
  bool restrictionResetDue_{false};               // resetRestriction() not yet applied
  double roadmapWork_{0.0};  // check work of the roadmap since the restriction's reset
  std::vector<const ompl::base::State*> sectionStates_;
  std::vector<double> sectionS_;

  // Scratch, allocated once: the hot loop allocates nothing but the
  // states of new vertices.
  spaces::OwnedState qRand_, qNext_, qTmp_, lastValid_;
  spaces::OwnedState base_, fibreA_, fibreB_, fibreC_, fibreD_;
  std::vector<VertexId> candidates_, route_;
  std::vector<GraphPoint> targets_;
  std::vector<std::pair<double, VertexId>> ranked_;

  void sampleLevel1();
  GraphPoint sampleBundle();
  GraphPoint sampleLowerPath();
  /// The point of the lower shortest path at arc length u.
  GraphPoint lowerPathPoint(double u) const;
  /// One RRT-Connect iteration over p_{k-1}; on success adds the section
  /// found to G_k, which connects start and goal.
  void growRestriction();
  /// Starts the restriction search over (new p_{k-1}, or after a section):
  /// the trees are rebuilt when the search next runs (startRestriction), so
  /// that a level solved by lifting never builds them.
  void resetRestriction();
  void startRestriction();
  /// Whether this growth call goes to the restriction (restrictionShare).
  bool restrictionsTurn();
  /// The goal of this level above the end of p_{k-1}.
  VertexId goalAboveLowerPath() const { return goals_[lower_->pathGoal_]; }
  void addRoadmapWork(double work) {
    roadmapWork_ += work;
    stats_.roadmapWork += work;
  }
  /// R, or PRM*'s k(n) = ceil(e (1 + 1/d) log n) with the star strategy
  /// (n vertices, d the level's dimension).
  unsigned neighbourCount() const;
  /// Whether a sample's edges are straight: on level 1, with
  /// connect=straight, and always in QMP*, whose k(n) graph connects
  /// would add a vertex per lower vertex crossed (docs/design.md).
  bool straightConnect() const {
    return lower_ == nullptr || optimal_ || settings_.connect == ConnectStrategy::Straight;
  }
  void neighbours(VertexId v);
  /// Adds v to the nearest-neighbour structure and connects it to its R
  /// neighbours (Algorithm 2).
  void connectNew(VertexId v, const ompl::base::PlannerTerminationCondition& ptc);
  void connectStraight(VertexId from, VertexId to,
                       const ompl::base::PlannerTerminationCondition& ptc);
  void connectAlongGraph(VertexId from, VertexId to);
  /// Adds `state` (reached from vertex `prev`) as a vertex with an edge.
  /// `length`: the distance from prev's state to `state` if known (else < 0).
  VertexId extend(VertexId prev, const ompl::base::State* state, GraphPoint anchor,
                  double length = -1.0);
  /// Checks prev -> target; on success adds the target (or links the
  /// existing vertex `existing`); on failure adds the last valid state.
  /// Returns the vertex reached and whether the whole motion was valid.
  /// StateSpace::validSegmentCount(a, b), from the known distance on a
  /// RealVectorStateSpace (whose count is OMPL's default formula).
  double segmentWork(const ompl::base::State* a, const ompl::base::State* b, double distance) const;
  /// `partial` false: a failed motion adds nothing. `distance`: from prev's
  /// state to the target if known (else < 0).
  std::pair<VertexId, bool> step(VertexId prev, const ompl::base::State* target,
                                 GraphPoint prevAnchor, GraphPoint targetAnchor, VertexId existing,
                                 bool partial = true, double distance = -1.0);
  /// A point a fraction f of the way between two points of G_{k-1} that
  /// share an edge (or a vertex).
  GraphPoint between(const GraphPoint& p, const GraphPoint& q, double f) const;
  EdgeId edgeBetween(const Roadmap& g, VertexId a, VertexId b) const;
  bool liftOrder(int order, const ompl::base::PlannerTerminationCondition& ptc);
  /// Step j of a lift in `order`: writes its fibre to c and returns the
  /// index on p_{k-1} of the vertex it lies above.
  std::size_t liftWaypoint(int order, std::size_t j, ompl::base::State* c) const;
  /// Whether order 3 (one fibre coordinate at a time) is tried: on a real
  /// fibre of two or more coordinates, with lift_fibre_axes on.
  bool axisOrderApplies() const;
  /// Queues v for the nearest-neighbour structure (see flushNN).
  void addToNN(VertexId v);
  /// Adds the queued vertices to nn_, in the order they were queued.
  void flushNN();
  void publish();
};

}  // namespace qmp::planners
