/// @file
/// @brief QMP, the Quotient-space roadMap Planner (Orthey, Escande, Yoshida,
/// IROS 2018), as an ompl::base::Planner.
///
/// The planner is given the levels M_1 ... M_K, coarse to fine, each an OMPL
/// SpaceInformation with the validity checker of its nested robot. The
/// problem definition is set on the last level (the full robot); start and
/// goals of lower levels are its projections. The goal is an
/// ompl::base::GoalState, a GoalStates (several goal states), or any
/// GoalSampleableRegion (goal_samples states are drawn from it).
///
/// Algorithm 3 of the paper: level k+1 is created and pushed on the
/// priority queue once level k first connects its start and goal; the queue
/// pops the level of lowest density V_k = |G_k| / (mu(C_k) L_{k-1}).
/// Level 1 is PRM (Algorithms 1 and 2); a level k > 1 samples
/// SampleGraph(G_{k-1}) o Sample(C_k) (Algorithm 5).
///
/// `mode=paper` is the paper's algorithm; the default adds the parts
/// described in docs/design.md, with their measurements.
///
/// Several queries: clearQuery() (or a new start or goal) keeps every
/// level's roadmap; the next solve() adds the new start and goals to them.
///
/// QMPstar (QMP*, QMP with the star strategy, as OMPL's PRMstar is PRM with
/// it) is asymptotically optimal in the spirit of PRM*: every level
/// connects a new vertex to its k(n) = ceil(e (1 + 1/d) log n) nearest
/// (n vertices, d the level's dimension), and solve() does not stop at the
/// first path: all levels keep growing until the termination condition, or
/// until the best path of the full robot meets the problem's optimization
/// objective (path length if it has none, whose threshold no path meets).
/// Each cheaper certified path is added to the problem definition and
/// reported to its intermediate solution callback. See docs/design.md.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include "qmp/planners/segment_rejecting.h"

namespace qmp::planners {

enum class Metric { Graph, Plain };
enum class ConnectStrategy { Graph, Straight };

/// The restriction search over one lower solution path p_{k-1}, as a
/// function of n, its iterations since p_{k-1} arrived.
struct RestrictionSchedule {
  double share{0.95};     ///< restriction_share: share of the level's check work at n = 0 (0: off)
  double decay{20000.0};  ///< restriction_decay: share(n) = share / (1 + n / decay)
  double tube{6.0};       ///< restriction_tube: first tube radius, in units of epsilon
  unsigned widen{2000};   ///< restriction_widen: doubles the tube every `widen` iterations
  /// restriction_max_doublings: at most this many doublings (widen 0: none), never
  /// wider than the lower space's extent.
  unsigned maxDoublings{12};
  /// restriction_approximate_nn: once the tube spans the lower space, the
  /// probability that a nearest-node query is approximate (the nearest of
  /// about sqrt(n) nodes).
  double approximateNN{0.5};

  double shareAt(std::size_t n) const;
  /// The tube radius at n, for epsilon and the lower space's extent.
  double tubeAt(std::size_t n, double epsilon, double extent) const;
  /// Whether the tube spans the lower space at n (never if widen is 0).
  bool fullAt(std::size_t n, double epsilon, double extent) const;
};

/// Every tunable of QMP, each the parameter named in its comment (ranges
/// in docs/design.md and enforced: out of range is a qmp::InputError).
struct QMPSettings {
  unsigned nearestNeighbors{10};  ///< nearest_neighbors: R
  /// candidate_factor: the graph metric re-ranks this many times R nearest
  /// candidates of the plain metric.
  unsigned candidateFactor{3};
  Metric metric{Metric::Graph};                        ///< metric: graph (paper) or plain
  ConnectStrategy connect{ConnectStrategy::Straight};  ///< connect: straight, or graph (paper)
  double pathBias{0.8};               ///< path_bias: heuristic (a), P(sample on p_{k-1}) at first
  double pathBiasDecay{500.0};        ///< path_bias_decay: bias / (1 + n / decay) after n samples
  double epsilon{0.01};               ///< epsilon: heuristic (b), the thickening radius
  bool liftPath{true};                ///< lift_path: lift p_{k-1} in the fibre orders
  bool liftOrderFromBelow{true};      ///< lift_order_from_below: first the one that lifted below
  bool liftFibreAxes{true};           ///< lift_fibre_axes: on real fibres, one axis at a time too
  unsigned sideStepTries{8};          ///< side_step_tries: side steps per blocked point
  double sideStepRadius{0.25};        ///< side_step_radius: their radius, fibre units
  unsigned maxSideStepPoints{4};      ///< side_step_points: blocked points per lift order
  bool connectWithinComponent{true};  ///< connect_within_component: Algorithm 2's edges
  RestrictionSchedule restriction;    ///< the restriction search over p_{k-1}
  double restrictionRange{0.05};      ///< restriction_range: step, fraction of M_k's extent
  double solvedLevelWeight{4.0};      ///< solved_level_weight: density factor of solved levels
  unsigned pathRefreshInterval{64};   ///< path_refresh: growths between updates of p_k
  unsigned goalSamples{8};            ///< goal_samples: states drawn from a goal region

  /// The paper's algorithm: no restriction search, no lifting, graph
  /// connect, every level by its density.
  static QMPSettings paper();
  /// Whether the parts beyond the paper are all off (mode=paper).
  bool isPaper() const;
  /// @throws InputError naming the first parameter out of its range.
  void validate() const;
};

/// Re-checks a solution of the full robot; returns the index of the first
/// failing segment, or -1 if the path is certified.
using PathCertifier = std::function<int(const ompl::geometric::PathGeometric&)>;
/// The same, looking at `stop` as it goes (empty: never stop); returns
/// kCertificationStopped if `stop` ended it.
using StoppableCertifier =
    std::function<int(const ompl::geometric::PathGeometric&, const std::function<bool()>& stop)>;
inline constexpr int kCertificationStopped = -2;

/// Statistics of one level, for progress reports and benchmarks.
struct LevelStats {
  std::size_t vertices{0};
  std::size_t edges{0};
  double totalLength{0.0};
  std::size_t samples{0};
  std::size_t invalidSamples{0};
  std::size_t rejectedEdges{0};
  std::size_t lowerPaths{0};             ///< lower solution paths p_{k-1} received (new or shorter)
  std::size_t lifts{0};                  ///< attempts to lift the lower path (per order)
  std::size_t liftsConnected{0};         ///< of which connected start and goal
  int liftOrder{-1};                     ///< order (0 to 3) of the last that connected, or -1
  std::size_t restrictionIterations{0};  ///< RRT-Connect iterations over p_{k-1}
  std::size_t restrictionConnected{0};   ///< of which connected start and goal
  /// Path parameters reached by the restriction's start and goal trees.
  double restrictionStartReach{0.0}, restrictionGoalReach{1.0};
  /// Collision-check work (one per state checked plus validSegmentCount
  /// per motion checked) of the roadmap and of the restriction search.
  double roadmapWork{0.0}, restrictionWork{0.0};
  bool solved{false};
};

class QMP : public ompl::base::Planner, public SegmentRejecting {
 public:
  /// @param levels M_1 ... M_K, coarse to fine; the last is the full robot.
  /// @param starStrategy QMP* (see above); QMPstar sets it.
  /// @throws InputError if two consecutive levels are not a supported quotient.
  explicit QMP(std::vector<ompl::base::SpaceInformationPtr> levels, const std::string& name = "QMP",
               bool starStrategy = false);
  ~QMP() override;

  using ompl::base::Planner::solve;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  /// Forgets start and goals, keeps every level's roadmap.
  void clearQuery() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  const QMPSettings& settings() const { return settings_; }
  /// @throws InputError if a value is out of its range (then nothing changes).
  void setSettings(const QMPSettings& s);

  /// A path of the full robot is returned only if this check passes;
  /// otherwise the failing edge leaves the roadmap and the search goes on.
  void setPathCertifier(PathCertifier certifier);
  /// The same with a certifier that can stop: QMP* stops the certification
  /// of a shorter path at the termination condition (and keeps its best);
  /// the first path is certified to the end, as by QMP.
  void setPathCertifier(StoppableCertifier certifier);

  /// The segment of the last solution failed a check made outside QMP (the
  /// same check as a path certifier's, made by the caller): its edge leaves
  /// the full robot's roadmap, and the next solve() searches on, as after a
  /// path certifier's rejection. False if `path` is not the full robot's
  /// current solution path.
  bool rejectSolutionSegment(const ompl::geometric::PathGeometric& path,
                             std::size_t segment) override;

  /// Reseeds the planner's own RNG; without it, the RNG is seeded from
  /// ompl::RNG's global seed.
  void setSeed(std::uint_fast32_t seed);

  std::size_t levelCount() const;
  /// Whether this is QMP*.
  bool starStrategy() const { return starStrategy_; }
  /// The cost of the best path returned in this query, under the
  /// objective that solve() used; +infinity before the first.
  double bestCost() const;
  std::vector<LevelStats> levelStats() const;
  /// Why the last solve() failed, empty if it succeeded.
  const std::string& failureReason() const { return failureReason_; }

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  bool starStrategy_;
  QMPSettings settings_;
  std::string failureReason_;
};

/// QMP*: QMP with the star strategy, under its own name.
class QMPstar : public QMP {
 public:
  explicit QMPstar(std::vector<ompl::base::SpaceInformationPtr> levels,
                   const std::string& name = "QMPstar")
      : QMP(std::move(levels), name, true) {}
};

}  // namespace qmp::planners
