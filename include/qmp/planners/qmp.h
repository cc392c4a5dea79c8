/// @file
/// @brief QMP, the Quotient-space roadMap Planner (Orthey, Escande, Yoshida,
/// IROS 2018), as an ompl::base::Planner.
///
/// The planner is given the levels M_1 ... M_K, coarse to fine, each an OMPL
/// SpaceInformation with the validity checker of its nested robot. The
/// problem definition is set on the last level (the full robot); start and
/// goal of lower levels are its projections. The goal must be an
/// ompl::base::GoalState (or a GoalStates with one state).
///
/// Algorithm 3 of the paper: level k+1 is created and pushed on the
/// priority queue once level k first connects its start and goal; the queue
/// pops the level of lowest density V_k = |G_k| / (mu(C_k) L_{k-1}).
/// Level 1 is PRM (Algorithms 1 and 2); a level k > 1 samples
/// SampleGraph(G_{k-1}) o Sample(C_k) (Algorithm 5).
///
/// Options beyond the paper, each a parameter so both can be measured (see
/// QMPSettings): straight-line connect (the default) instead of the
/// paper's graph connect, the plain metric, lifting the lower solution
/// path, an RRT-Connect search of the restriction of each level over the
/// lower path (restriction_*), and a lower weight in the queue for solved
/// levels. restriction_share=0 lift_path=0 connect=graph
/// solved_level_weight=1 is the paper's algorithm.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

namespace qmp::planners {

enum class Metric { Graph, Plain };
enum class ConnectStrategy { Graph, Straight };
/// What the restriction's share counts: growth calls, or motion-check work.
enum class ShareOf { Turns, Work };

/// Every tunable of QMP. The paper's values are the defaults except where a
/// comment says "beyond the paper"; each such default names the paper's value.
struct QMPSettings {
  unsigned nearestNeighbors{10};  ///< R
  Metric metric{Metric::Graph};
  /// The paper connects along the lower graph (Graph). Straight is the
  /// default because it measured faster on the double L-shape (7 of 8 runs
  /// solved, median 1.7 s, against 3 of 8 within 20 s; benchmarks/README.md):
  /// every crossed lower vertex adds a vertex to G_k, which inflates |G_k|,
  /// its density and the motion checks per sample.
  ConnectStrategy connect{ConnectStrategy::Straight};
  /// Heuristic (a): probability of sampling the lower shortest path.
  double pathBias{0.8};
  /// p = pathBias / (1 + n / pathBiasDecay), n = samples taken from the path.
  double pathBiasDecay{500.0};
  /// Beyond the paper: p never drops below this floor (0: the paper's
  /// diminishing bias, which tends to 0).
  double pathBiasFloor{0.0};
  /// Heuristic (b): radius of the graph-thickening ball (0 turns it off).
  double epsilon{0.01};
  /// Beyond the paper: the thickening radius of samples drawn from the
  /// lower shortest path (negative: epsilon, as in the paper). A wider tube
  /// around p_{k-1} finds the sections that pass beside a spurious path.
  double pathEpsilon{-1.0};
  /// Beyond the paper: lift the lower solution path whenever it improves.
  bool liftPath{true};
  unsigned sideStepTries{8};      ///< side steps in the fibre per blocked point
  double sideStepRadius{0.25};    ///< radius of the side steps, fibre units
  unsigned maxSideStepPoints{4};  ///< blocked points per lift order
  /// Paper (Algorithm 2): connect q_rand to all R neighbours, even those
  /// already in its component. false skips them (fewer motion checks, a
  /// sparser roadmap).
  bool connectWithinComponent{true};
  /// Beyond the paper: the share of a level's growth spent on
  /// RRT-Connect iterations in the restriction of M_k over the lower
  /// shortest path p_{k-1} (0: the paper, which only samples it).
  /// Measured (session 2, by turns, 20 s limits): on the double L-shape
  /// (20 seeds) 0.95 solved 20/20, median 0.09 s, and 0.8 19/20, median
  /// 0.11 s; on the KUKA windshield and Baxter primitives (8 and 6 seeds)
  /// 0.95 halved the median of 0.8 (1.2 s against 1.9 s; 0.56 s against
  /// 1.4 s).
  double restrictionShare{0.95};
  /// Beyond the paper: a new p_{k-1} keeps the restriction search's two
  /// trees, and only its tube and share start over (false: the trees are
  /// dropped and the search restarts from q^I_k and q^G_k, as sessions 2
  /// to 4 built it). Solve-time medians (means), session 5, with
  /// restrictionConnectFromLast, both off against both on: KUKA, paired
  /// runs over seeds 1-96, 0.87 (1.14) and 0.80 (1.00) s; unpaired, double
  /// L (seeds 1-96) 0.10 (1.62) and 0.08 (1.61) s, Baxter (1-48) 0.50
  /// (0.68) and 0.43 (0.62) s, snake (1-48) 0.051 (0.082) and 0.050
  /// (0.081) s.
  bool restrictionKeepTrees{true};
  /// The restriction's greedy connection steps from its newest node
  /// (false: from the tree's nearest node at every step, one more
  /// nearest-neighbour query per step). KUKA, seeds 1-96, trees kept,
  /// unpaired: median (mean) 0.79 (0.93) s against 0.81 (1.03) s.
  bool restrictionConnectFromLast{true};
  /// What the share is a share of. Turns: growth calls, as session 2 built
  /// it. Work (default): the level's collision-check work since p_{k-1}
  /// arrived, counted as one per state checked plus OMPL's
  /// validSegmentCount of each motion checked (deterministic, unlike
  /// time). A roadmap sample connects to R neighbours along the lower graph
  /// and costs several restriction iterations, so by turns the roadmap
  /// took 76 % of the KUKA's time with the restriction at 57 % of the turns
  /// (perf, seed 3). CPU medians (means) over seeds 1-24 (session 4),
  /// turns against work: KUKA 2.1 (2.8) and 0.91 (1.19) s, Baxter 2.6
  /// (2.8) and 1.0 (1.4) s, double L 0.18 (0.23) and 0.10 (0.81) s, the
  /// mean from one seed of 17.0 s; snake 0.12 and 0.10 s (seeds 1-8).
  ShareOf restrictionShareOf{ShareOf::Work};
  /// The share is restrictionShare / (1 + n / restrictionDecay) after n
  /// iterations over one p_{k-1}. With 20 s limits, 20000 solved the
  /// double L 20/20 (median 0.12 s) and the KUKA primitive 8/8 (1.8 s);
  /// 5000 slowed the KUKA to 7.5 s, and no decay left a double L seed
  /// unsolved on a spurious sphere path.
  double restrictionDecay{20000.0};
  /// The decay counts only the iterations after the tube has widened to
  /// span the lower space, so a p_{k-1} keeps the full share while its
  /// tube still widens (false, the default: from the first iteration).
  /// Paired runs over seeds 1-96 (session 5), off against on: KUKA median
  /// 0.84 against 0.61 s (mean 0.97 against 0.68 s, faster in 65 of 96);
  /// double L median 0.093 against 0.080 s, but 1 against 3 runs
  /// unsolved within 60 s, and 6 against 10 runs over 3 s: the double
  /// L's slow runs need the level-2 roadmap's part.
  bool restrictionDecayAfterWidening{false};
  /// Extension step of that search, as a fraction of M_k's maximum extent.
  double restrictionRange{0.05};
  /// Once the tube spans the lower space (after restrictionWiden times its
  /// doublings), the probability that a nearest-node query of that search
  /// is approximate: the nearest of about sqrt(n) of the tree's nodes
  /// (OMPL's NearestNeighborsSqrtApprox) instead of the nearest (GNAT).
  /// 0 is session 5's search. Paired runs (session 6), 0 against 0.5:
  /// double L (seeds 1-96) median 0.089 against 0.088 s, mean 1.44
  /// against 0.59 s, slowest 60 s (unsolved) against 25 s (in a slow run
  /// of session 5 the trees stalled on either side of the hole); KUKA
  /// median 0.78 against 0.77 s, mean 0.92 against 0.94 s; Baxter's and
  /// the snake's runs (seeds 1-48) did not change. 1 cut the double L's
  /// mean to 0.51 s but doubled the KUKA's slow runs (slowest 2.9 against
  /// 6.2 s); 0.5 from the first iteration slowed the KUKA to 1.15 s.
  double restrictionApproximateNN{0.5};
  /// Thickening of the restriction's base samples, in the lower space's
  /// units (negative: 6 epsilon, so 0.06 for free-floating robots and 0.6
  /// rad for fixed-base arms with the paper's epsilon).
  double restrictionTube{-1.0};
  /// The tube doubles after this many iterations over one p_{k-1} without
  /// a section (0: never), so a spurious p_{k-1} widens into a plain
  /// RRT-Connect of M_k around it. On the KUKA windshield (primitive
  /// copy, 20 s limit) 2000 solved 6 of 6 seeds, median 1.7 s; 0 solved
  /// 5 of 6, median 8.4 s.
  unsigned restrictionWiden{2000};
  /// Beyond the paper: the density priority queue weighs a solved level
  /// below the newest one by this factor, so it takes 1/factor of the
  /// turns it would take (1: the paper, every level by its density). A
  /// solved level's growth mostly re-searches and shortens its path, and
  /// each shorter path restarts the level above's restriction search.
  /// CPU medians (means) in s over seeds 1-24 (session 4, restriction by
  /// work), w = 1, 4, 16, 64: KUKA 0.91 (1.19), 0.70 (0.77), 1.09 (1.33),
  /// 0.60 (0.89); Baxter 1.02 (1.38), 0.82 (1.01), 0.54 (0.89), 0.42
  /// (0.53); double L 0.10 (0.81), 0.10 (0.24), 0.11 (3.76), 0.10 (1.32);
  /// snake 0.11 (0.12), 0.11 (0.14), 0.08 (0.10), 0.07 (0.09). 4 is the
  /// default: a lower mean than the paper's 1 on the KUKA, Baxter and the
  /// double L (about the same on the snake), while larger weights starve
  /// the double L's sphere level, whose first paths are often spurious.
  double solvedLevelWeight{4.0};
  /// Growth calls of a solved level between two updates of its shortest
  /// path p_k (an improved p_k is lifted to the level above).
  unsigned pathRefreshInterval{64};
};

/// Re-checks a solution of the full robot; returns the index of the first
/// failing segment, or -1 if the path is certified.
using PathCertifier = std::function<int(const ompl::geometric::PathGeometric&)>;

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
  std::size_t restrictionIterations{0};  ///< RRT-Connect iterations over p_{k-1}
  std::size_t restrictionConnected{0};   ///< of which connected start and goal
  /// Path parameters reached by the restriction's start and goal trees.
  double restrictionStartReach{0.0}, restrictionGoalReach{1.0};
  /// Collision-check work (one per state checked plus validSegmentCount
  /// per motion checked) of the roadmap and of the restriction search.
  double roadmapWork{0.0}, restrictionWork{0.0};
  bool solved{false};
};

class QMP : public ompl::base::Planner {
 public:
  /// @param levels M_1 ... M_K, coarse to fine; the last is the full robot.
  /// @throws InputError if two consecutive levels are not a supported quotient.
  explicit QMP(std::vector<ompl::base::SpaceInformationPtr> levels,
               const std::string& name = "QMP");
  ~QMP() override;

  using ompl::base::Planner::solve;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  QMPSettings& settings() { return settings_; }
  const QMPSettings& settings() const { return settings_; }
  void setSettings(const QMPSettings& s) { settings_ = s; }

  /// A path of the full robot is returned only if this check passes;
  /// otherwise the failing edge leaves the roadmap and the search goes on.
  void setPathCertifier(PathCertifier certifier);

  /// Reseeds the planner's own RNG; without it, the RNG is seeded from
  /// ompl::RNG's global seed.
  void setSeed(std::uint_fast32_t seed);

  std::size_t levelCount() const;
  std::vector<LevelStats> levelStats() const;
  /// Why the last solve() failed, empty if it succeeded.
  const std::string& failureReason() const { return failureReason_; }

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  QMPSettings settings_;
  std::string failureReason_;
};

}  // namespace qmp::planners
