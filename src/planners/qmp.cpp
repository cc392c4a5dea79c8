#include "qmp/planners/qmp.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <sstream>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>
#include <ompl/util/String.h>

#include "level.h"
#include "params.h"
#include "qmp/error.h"
#include "qmp/spaces/motion_stop.h"
#include "qmp/spaces/quotient_space.h"

namespace qmp::planners {
namespace ob = ompl::base;
namespace og = ompl::geometric;

// Algorithm 3 of the paper, with the levels in a vector: the "priority
// queue" is a scan for the lowest density over the active levels, which
// keeps every density fresh (V_{k+1} changes whenever G_k grows) and costs
// O(K) per iteration against the motion checks of one growth.
class QMP::Impl {
 public:
  Impl(std::vector<ob::SpaceInformationPtr> spaces, const QMPSettings& settings, bool star)
      : spaces_(std::move(spaces)), settings_(settings), star_(star) {
    for (std::size_t k = 0; k < spaces_.size(); ++k) {
      progress_.push_back(std::make_unique<AtomicStats>());
    }
    reset();
  }

  void reset() {
    levels_.clear();
    for (std::size_t k = 0; k < spaces_.size(); ++k) {
      Level* lower = k == 0 ? nullptr : levels_.back().get();
      levels_.push_back(
          std::make_unique<Level>(k, spaces_[k], lower, settings_, rng_, *progress_[k]));
      progress_[k]->vertices = 0;
      progress_[k]->edges = 0;
    }
    starts_.clear();
    goals_.clear();
    active_ = 0;
    initialised_ = false;
    queryCleared_ = false;
    query_ = Query{};
    opt_.reset();
    forgetBest();
  }

  /// QMP* plans as QMP until the full robot's first certified path, then
  /// with the star strategy on every level (docs/design.md).
  void setBest(const ob::Cost& cost) {
    best_ = cost;
    haveBest_ = true;
    bestCost_.store(cost.value(), std::memory_order_relaxed);
    for (auto& level : levels_) level->setOptimal(true);
  }
  void forgetBest() {
    haveBest_ = false;
    bestCost_.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
    for (auto& level : levels_) level->setOptimal(false);
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc, QMP& planner);
  /// One OMPL_INFORM line per active level: where the samples went.
  void reportLevels(const QMP& planner) const;
  void exportData(ob::PlannerData& data) const;

  std::vector<ob::SpaceInformationPtr> spaces_;
  const QMPSettings& settings_;
  const bool star_;
  // QMP*: the objective of the last solve() and the best path's cost under
  // it (an atomic for the progress property).
  ob::OptimizationObjectivePtr opt_, lengthObjective_;
  ob::Cost best_;
  bool haveBest_{false};
  std::atomic<double> bestCost_{std::numeric_limits<double>::infinity()};
  ompl::RNG rng_;
  std::vector<std::unique_ptr<AtomicStats>> progress_;
  std::vector<std::unique_ptr<Level>> levels_;
  std::vector<spaces::OwnedState> starts_;              // q^I_k
  std::vector<std::vector<spaces::OwnedState>> goals_;  // the q^G_k, one per goal state
  std::size_t active_{0};
  bool initialised_{false};
  bool queryCleared_{false};  // clearQuery() was called: the next solve() starts a new query
  StoppableCertifier certifier_;
  mutable std::vector<spaces::OwnedState> exported_;

 private:
  /// The query the levels hold, as it was given, to notice a new one.
  struct Query {
    const ob::ProblemDefinition* pdef{nullptr};
    const ob::Goal* goal{nullptr};
    spaces::OwnedState start;
    std::vector<spaces::OwnedState> goalStates;  // of a GoalState or GoalStates
  };
  Query query_;

  /// The goal states of the full robot: a GoalState's, a GoalStates', or
  /// goal_samples states drawn from a sampleable region. False if the goal
  /// is of none of these kinds.
  bool goalStates(const ob::Goal* goal, std::vector<spaces::OwnedState>& out);
  Query describeQuery(const ob::ProblemDefinition& pdef) const;
  bool sameQuery(const Query& q) const;
  /// Projects start and goals onto every level and checks them; the goals
  /// that are invalid on some level are dropped, unless all are.
  ob::PlannerStatus beginQuery(QMP& planner);
  void activate(std::size_t k, const ob::PlannerTerminationCondition& ptc);
  /// Handles the newest level after it connected; true if the full robot
  /// now has a certified path.
  bool onConnected(const ob::PlannerTerminationCondition& ptc, QMP& planner);
  /// Re-checks and certifies the full robot's p_K; true if it passed (and
  /// was added to the problem definition, if QMP* found none cheaper).
  /// QMP* stops certifying a path after its first at `ptc`.
  bool offerTopPath(const ob::PlannerTerminationCondition& ptc, QMP& planner);
  /// QMP*: the problem's objective (path length if none), and the top
  /// level's path costs under it.
  void useObjective(QMP& planner);
  /// Growths of a solved level between updates of its path: path_refresh,
  /// and in QMP* after its first path at least n/16 for n vertices, so that the searches (over
  /// about n k(n) edges each) cost about as much as the growths between.
  std::size_t refreshInterval(const Level& level) const {
    const std::size_t every = settings_.pathRefreshInterval;
    return star_ && haveBest_ ? std::max(every, level.graph().vertexCount() / 16) : every;
  }
  /// QMP*: whether the best path meets the objective's threshold.
  bool satisfied() const { return star_ && haveBest_ && opt_->isSatisfied(best_); }
  /// The loop of Algorithm 3 until the termination condition (or, for QMP,
  /// the first path); true if the full robot has a path.
  bool grow(const ob::PlannerTerminationCondition& ptc, QMP& planner);
  std::string levelName(std::size_t k) const {
    return "level " + std::to_string(k + 1) + " (" +
           spaces::describeSpace(*spaces_[k]->getStateSpace()) + ")";
  }
  /// Why `state` (of the full robot, projected to `projected` on every
  /// level) cannot be used, empty if it can.
  std::string checkOnLevels(const std::vector<spaces::OwnedState>& projected,
                            const std::string& what) const;
  std::vector<spaces::OwnedState> projectDown(const ob::State* full) const;
};

bool QMP::Impl::goalStates(const ob::Goal* goal, std::vector<spaces::OwnedState>& out) {
  const auto& si = spaces_.back();
  out.clear();
  const auto copy = [&](const ob::State* s) {
    out.emplace_back(si->getStateSpace());
    si->copyState(out.back().get(), s);
  };
  if (const auto* gs = dynamic_cast<const ob::GoalState*>(goal)) {
    copy(gs->getState());
  } else if (const auto* gss = dynamic_cast<const ob::GoalStates*>(goal)) {
    for (std::size_t i = 0; i < gss->getStateCount(); ++i) copy(gss->getState(i));
  } else if (const auto* region = dynamic_cast<const ob::GoalSampleableRegion*>(goal)) {
    // goal_samples valid states, with at most ten draws per state kept.
    spaces::OwnedState s(si->getStateSpace());
    const std::size_t wanted =
        std::min<std::size_t>(settings_.goalSamples, region->maxSampleCount());
    for (std::size_t draw = 0; draw < 10 * wanted && out.size() < wanted; ++draw) {
      if (!region->canSample()) break;
      region->sampleGoal(s.get());
      if (si->satisfiesBounds(s.get()) && si->isValid(s.get())) copy(s.get());
    }
  } else {
    return false;
  }
  return true;
}

QMP::Impl::Query QMP::Impl::describeQuery(const ob::ProblemDefinition& pdef) const {
  Query q;
  q.pdef = &pdef;
  q.goal = pdef.getGoal().get();
  const auto& space = spaces_.back()->getStateSpace();
  if (pdef.getStartStateCount() > 0) {
    q.start = spaces::OwnedState(space);
    space->copyState(q.start.get(), pdef.getStartState(0));
  }
  const auto copy = [&](const ob::State* s) {
    q.goalStates.emplace_back(space);
    space->copyState(q.goalStates.back().get(), s);
  };
  if (const auto* gs = dynamic_cast<const ob::GoalState*>(q.goal)) {
    copy(gs->getState());
  } else if (const auto* gss = dynamic_cast<const ob::GoalStates*>(q.goal)) {
    for (std::size_t i = 0; i < gss->getStateCount(); ++i) copy(gss->getState(i));
  }
  return q;
}

bool QMP::Impl::sameQuery(const Query& q) const {
  const auto& space = *spaces_.back()->getStateSpace();
  const auto equal = [&](const spaces::OwnedState& a, const spaces::OwnedState& b) {
    return static_cast<bool>(a) == static_cast<bool>(b) &&
           (!a || space.equalStates(a.get(), b.get()));
  };
  if (q.pdef != query_.pdef || q.goal != query_.goal || !equal(q.start, query_.start) ||
      q.goalStates.size() != query_.goalStates.size()) {
    return false;
  }
  for (std::size_t i = 0; i < q.goalStates.size(); ++i)
    if (!equal(q.goalStates[i], query_.goalStates[i])) return false;
  return true;
}

std::vector<spaces::OwnedState> QMP::Impl::projectDown(const ob::State* full) const {
  const std::size_t K = spaces_.size();
  std::vector<spaces::OwnedState> out(K);
  for (std::size_t k = K; k-- > 0;) {
    out[k] = spaces::OwnedState(spaces_[k]->getStateSpace());
    if (k + 1 == K) {
      spaces_[k]->copyState(out[k].get(), full);
    } else {
      levels_[k + 1]->quotient().project(out[k + 1].get(), out[k].get());
    }
  }
  return out;
}

std::string QMP::Impl::checkOnLevels(const std::vector<spaces::OwnedState>& projected,
                                     const std::string& what) const {
  for (std::size_t k = spaces_.size(); k-- > 0;) {
    const auto& si = spaces_[k];
    if (si->satisfiesBounds(projected[k].get()) && si->isValid(projected[k].get())) continue;
    return k + 1 == spaces_.size()
               ? what + " state is invalid (out of bounds or in collision)"
               : what + " projected onto " + levelName(k) +
                     " is invalid: the nested robot collides, so the levels do not nest";
  }
  return {};
}

ob::PlannerStatus QMP::Impl::beginQuery(QMP& planner) {
  const auto& pdef = planner.getProblemDefinition();
  const std::size_t K = spaces_.size();
  if (pdef->getStartStateCount() == 0) {
    planner.failureReason_ = "QMP needs a start state";
    return ob::PlannerStatus::INVALID_START;
  }
  std::vector<spaces::OwnedState> full;
  if (!goalStates(pdef->getGoal().get(), full)) {
    planner.failureReason_ =
        "QMP needs a goal it can sample (GoalState, GoalStates or a GoalSampleableRegion)";
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  auto start = projectDown(pdef->getStartState(0));
  const std::string startWhy = checkOnLevels(start, "start");
  if (!startWhy.empty()) {
    planner.failureReason_ = startWhy;
    return ob::PlannerStatus::INVALID_START;
  }
  std::vector<std::vector<spaces::OwnedState>> goals(K);
  std::string goalWhy = full.empty() ? "no valid goal state could be drawn from the goal" : "";
  for (const auto& g : full) {
    auto projected = projectDown(g.get());
    const std::string why = checkOnLevels(projected, "goal");
    if (!why.empty()) {
      if (goalWhy.empty()) goalWhy = why;
      continue;
    }
    for (std::size_t k = 0; k < K; ++k) goals[k].push_back(std::move(projected[k]));
  }
  if (goals.back().empty()) {
    planner.failureReason_ = goalWhy;
    return ob::PlannerStatus::INVALID_GOAL;
  }
  // A new query on roadmaps kept from an earlier one: each level forgets
  // its start, goals and paths, and the old solutions are not solutions.
  for (auto& level : levels_) level->endQuery();
  if (initialised_ && query_.pdef == pdef.get()) pdef->clearSolutionPaths();
  forgetBest();
  starts_ = std::move(start);
  goals_ = std::move(goals);
  query_ = describeQuery(*pdef);
  queryCleared_ = false;
  active_ = 0;
  initialised_ = true;
  return ob::PlannerStatus::UNKNOWN;
}

void QMP::Impl::activate(std::size_t k, const ob::PlannerTerminationCondition& ptc) {
  std::vector<const ob::State*> goals;
  for (const auto& g : goals_[k]) goals.push_back(g.get());
  levels_[k]->beginQuery(starts_[k].get(), goals, ptc);
  active_ = k + 1;
  if (k > 0) levels_[k]->onNewLowerPath(ptc);
}

bool QMP::Impl::onConnected(const ob::PlannerTerminationCondition& ptc, QMP& planner) {
  while (active_ > 0 && !ptc) {
    Level& L = *levels_[active_ - 1];
    if (L.solved() || !L.connected()) return false;
    L.updatePath();
    if (active_ < levels_.size()) {
      L.setSolved(true);
      if (ompl::msg::getLogLevel() <= ompl::msg::LOG_INFO) {  // the name costs a few strings
        OMPL_INFORM("%s: %s solved with %zu vertices", planner.getName().c_str(),
                    levelName(active_ - 1).c_str(), L.graph().vertexCount());
      }
      activate(active_, ptc);
      continue;
    }
    return offerTopPath(ptc, planner);
  }
  return false;
}

bool QMP::Impl::offerTopPath(const ob::PlannerTerminationCondition& ptc, QMP& planner) {
  // The full robot: re-validate the path before anyone sees it.
  Level& L = *levels_.back();
  const auto& si = L.si();
  auto path = std::make_shared<og::PathGeometric>(si);
  for (VertexId v : L.path()) path->append(L.graph().state(v));
  int failed = -1;
  for (std::size_t i = 0; i + 1 < path->getStateCount() && failed < 0; ++i) {
    if (!si->isValid(path->getState(i + 1)) ||
        !si->checkMotion(path->getState(i), path->getState(i + 1))) {
      failed = static_cast<int>(i);
    }
  }
  if (failed < 0 && certifier_) {
    std::function<bool()> stop;
    if (haveBest_) stop = [&ptc] { return ptc(); };
    failed = certifier_(*path, stop);
  }
  // A certification, or a motion check, that the stop cut short proves
  // nothing: the segment stays, and the path is offered again by a later
  // solve().
  if (failed == kCertificationStopped || (failed >= 0 && ptc)) {
    L.forgetPathCost();
    return haveBest_;
  }
  if (failed >= 0) {
    OMPL_WARN("%s: path segment %d failed the re-check; removing it and searching on",
              planner.getName().c_str(), failed);
    L.rejectPathSegment(static_cast<std::size_t>(failed));
    return false;
  }
  L.setSolved(true);
  const auto& pdef = planner.getProblemDefinition();
  if (!star_) {
    pdef->addSolutionPath(path, false, 0.0, planner.getName());
    return true;
  }
  const ob::Cost cost = path->cost(opt_);
  if (haveBest_ && !opt_->isCostBetterThan(cost, best_)) return true;
  setBest(cost);
  ob::PlannerSolution solution(path);
  solution.setPlannerName(planner.getName());
  solution.setOptimized(opt_, cost, opt_->isSatisfied(cost));
  pdef->addSolutionPath(solution);
  if (const auto& report = pdef->getIntermediateSolutionCallback()) {
    std::vector<const ob::State*> states(path->getStates().begin(), path->getStates().end());
    report(&planner, states, cost);
  }
  return true;
}

void QMP::Impl::useObjective(QMP& planner) {
  const auto& pdef = planner.getProblemDefinition();
  ob::OptimizationObjectivePtr opt = pdef->getOptimizationObjective();
  if (!opt) {
    // As OMPL's PRMstar: path length, whose default threshold (0) no path meets.
    if (!lengthObjective_)
      lengthObjective_ = std::make_shared<ob::PathLengthOptimizationObjective>(spaces_.back());
    opt = lengthObjective_;
  }
  if (opt == opt_) return;
  opt_ = opt;
  Level& top = *levels_.back();
  forgetBest();  // a new objective: the best path is measured anew
  if (dynamic_cast<const ob::PathLengthOptimizationObjective*>(opt.get()) != nullptr) {
    top.setMotionCost(nullptr);
  } else {
    top.setMotionCost([opt = opt.get()](const ob::State* a, const ob::State* b) {
      return opt->motionCost(a, b).value();
    });
  }
}

void QMP::Impl::reportLevels(const QMP& planner) const {
  for (std::size_t k = 0; k < active_; ++k) {
    const LevelStats s = levels_[k]->stats();
    OMPL_INFORM(
        "%s: %s: %zu vertices, %zu edges, %zu samples (%zu invalid), %zu edges rejected, "
        "%zu lower paths, %zu lifts (%zu connected), %zu restriction iterations (%zu "
        "connected; trees reach s = %.2f and %.2f); check work: roadmap %.0f, restriction %.0f",
        planner.getName().c_str(), levelName(k).c_str(), s.vertices, s.edges, s.samples,
        s.invalidSamples, s.rejectedEdges, s.lowerPaths, s.lifts, s.liftsConnected,
        s.restrictionIterations, s.restrictionConnected, s.restrictionStartReach,
        s.restrictionGoalReach, s.roadmapWork, s.restrictionWork);
  }
}

bool QMP::Impl::grow(const ob::PlannerTerminationCondition& ptc, QMP& planner) {
  Level& top = *levels_.back();
  while (!ptc && !satisfied()) {
    // The weight hurries the first path of the full robot (a solved
    // level's shorter paths restart the restriction search above it);
    // QMP* has no restriction search left after it, and weighs all alike.
    const double weight = star_ && haveBest_ ? 1.0 : settings_.solvedLevelWeight;
    Level* best = nullptr;
    double bestDensity = 0.0;
    for (std::size_t k = 0; k < active_; ++k) {
      double d = levels_[k]->density();
      if (k + 1 < active_ && levels_[k]->solved()) d *= weight;
      if (best == nullptr || d < bestDensity) {
        best = levels_[k].get();
        bestDensity = d;
      }
    }
    best->grow(ptc);
    const std::size_t k = best->index();
    // A solved lower level whose shortest path improved lifts it again.
    if (k + 1 < active_ && best->growsSincePathUpdate() >= refreshInterval(*best) &&
        best->updatePath() && !levels_[k + 1]->solved()) {
      levels_[k + 1]->onNewLowerPath(ptc);
    }
    if (!top.solved()) {
      if (onConnected(ptc, planner) && !star_) return true;
    } else if (best == &top && top.growsSincePathUpdate() >= refreshInterval(top) &&
               top.updatePath()) {
      offerTopPath(ptc, planner);  // QMP*: a shorter path of the full robot
    }
  }
  return top.solved() || haveBest_;
}

ob::PlannerStatus QMP::Impl::solve(const ob::PlannerTerminationCondition& ptc, QMP& planner) {
  planner.failureReason_.clear();
  if (!initialised_ || queryCleared_ ||
      !sameQuery(describeQuery(*planner.getProblemDefinition()))) {
    const auto status = beginQuery(planner);
    if (status != ob::PlannerStatus::UNKNOWN) return status;
    activate(0, ptc);
  }
  if (star_) useObjective(planner);
  // QMP stops at its first path; QMP* grows on from where it stopped.
  if (!star_ && levels_.back()->solved()) return ob::PlannerStatus::EXACT_SOLUTION;
  if (onConnected(ptc, planner) && !star_) return ob::PlannerStatus::EXACT_SOLUTION;
  const bool solved = grow(ptc, planner);
  reportLevels(planner);
  if (solved) return ob::PlannerStatus::EXACT_SOLUTION;
  std::ostringstream why;
  why << "timeout: no path for the full robot within the time limit; reached "
      << levelName(active_ - 1) << " of " << levels_.size() << " (vertices per level:";
  for (std::size_t k = 0; k < active_; ++k) why << ' ' << levels_[k]->graph().vertexCount();
  why << ')';
  planner.failureReason_ = why.str();
  return ob::PlannerStatus::TIMEOUT;
}

void QMP::Impl::exportData(ob::PlannerData& data) const {
  // Every vertex is lifted to the full robot's space (with the start's
  // fibre on each level above) so that PlannerData holds states of one
  // space; the vertex tag is its level, 1-based.
  exported_.clear();
  const std::size_t K = levels_.size();
  for (std::size_t k = 0; k < active_; ++k) {
    const Roadmap& g = levels_[k]->graph();
    std::vector<unsigned> index(g.vertexCount());
    std::vector<spaces::OwnedState> chain;
    for (std::size_t j = k + 1; j < K; ++j) chain.emplace_back(spaces_[j]->getStateSpace());
    spaces::OwnedState fibre;
    for (VertexId v = 0; v < g.vertexCount(); ++v) {
      const ob::State* s = g.state(v);
      for (std::size_t j = k + 1; j < K; ++j) {
        const auto& q = levels_[j]->quotient();
        spaces::OwnedState c(q.fibre());
        q.projectFibre(starts_[j].get(), c.get());
        q.lift(s, c.get(), chain[j - k - 1].get());
        s = chain[j - k - 1].get();
      }
      exported_.emplace_back(spaces_[K - 1]->getStateSpace());
      spaces_[K - 1]->copyState(exported_.back().get(), s);
      ob::PlannerDataVertex pv(exported_.back().get(), static_cast<int>(k + 1));
      const bool top = k + 1 == K;
      const auto& goals = levels_[k]->goals();
      if (top && v == levels_[k]->start()) {
        index[v] = data.addStartVertex(pv);
      } else if (top && std::find(goals.begin(), goals.end(), v) != goals.end()) {
        index[v] = data.addGoalVertex(pv);
      } else {
        index[v] = data.addVertex(pv);
      }
    }
    for (VertexId v = 0; v < g.vertexCount(); ++v) {
      for (EdgeId e : g.incident(v)) {
        const auto& edge = g.edge(e);
        if (edge.a != v) continue;
        data.addEdge(index[edge.a], index[edge.b], ob::PlannerDataEdge(), ob::Cost(edge.length));
      }
    }
  }
}

// --- QMP -------------------------------------------------------------------

QMP::QMP(std::vector<ob::SpaceInformationPtr> levels, const std::string& name, bool starStrategy)
    : ob::Planner(levels.empty() ? nullptr : levels.back(), name), starStrategy_(starStrategy) {
  if (levels.empty()) throw InputError("QMP needs at least one level");
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = starStrategy;
  specs_.canReportIntermediateSolutions = starStrategy;
  impl_ = std::make_unique<Impl>(std::move(levels), settings_, starStrategy);

  declareParams(params(), settings_);

  for (std::size_t k = 0; k < impl_->spaces_.size(); ++k) {
    const std::string prefix = "level" + std::to_string(k + 1);
    AtomicStats* s = impl_->progress_[k].get();
    addPlannerProgressProperty(prefix + " vertices INTEGER",
                               [s] { return std::to_string(s->vertices.load()); });
    addPlannerProgressProperty(prefix + " edges INTEGER",
                               [s] { return std::to_string(s->edges.load()); });
  }
  if (starStrategy) {
    // As OMPL's optimizing planners name it, for ompl::tools::Benchmark.
    addPlannerProgressProperty("best cost REAL", [this] { return ompl::toString(bestCost()); });
  }
}

QMP::~QMP() = default;

void QMP::setup() {
  for (const auto& si : impl_->spaces_) {
    if (!si->isSetup()) si->setup();
  }
  ob::Planner::setup();
}

void QMP::clear() {
  ob::Planner::clear();
  impl_->reset();
  failureReason_.clear();
}

void QMP::clearQuery() {
  ob::Planner::clear();  // the input states only; Planner::clearQuery() would call clear()
  impl_->queryCleared_ = true;
  failureReason_.clear();
}

void QMP::setSettings(const QMPSettings& s) {
  s.validate();
  settings_ = s;
}

ob::PlannerStatus QMP::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  // A long motion check on any level (Level::step, the lifts, the path's
  // re-check) ends with the planner, not only the growth between checks.
  const spaces::StopScope stop(impl_->spaces_, [ptc] { return ptc(); });
  return impl_->solve(ptc, *this);
}

void QMP::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  impl_->exportData(data);
}

void QMP::setPathCertifier(PathCertifier certifier) {
  if (!certifier) {
    impl_->certifier_ = nullptr;
    return;
  }
  impl_->certifier_ = [certifier = std::move(certifier)](const og::PathGeometric& path,
                                                         const std::function<bool()>&) {
    return certifier(path);
  };
}

void QMP::setPathCertifier(StoppableCertifier certifier) {
  impl_->certifier_ = std::move(certifier);
}

bool QMP::rejectSolutionSegment(const og::PathGeometric& path, std::size_t segment) {
  if (impl_->levels_.empty() || impl_->active_ < impl_->levels_.size()) return false;
  Level& L = *impl_->levels_.back();
  if (!L.solved() || segment + 1 >= L.path().size() || path.getStateCount() != L.path().size())
    return false;
  const auto& si = L.si();
  for (std::size_t i = 0; i < L.path().size(); ++i)
    if (!si->equalStates(path.getState(i), L.graph().state(L.path()[i]))) return false;
  L.rejectPathSegment(segment);
  return true;
}

void QMP::setSeed(std::uint_fast32_t seed) { impl_->rng_.setLocalSeed(seed); }

std::size_t QMP::levelCount() const { return impl_->spaces_.size(); }

double QMP::bestCost() const { return impl_->bestCost_.load(std::memory_order_relaxed); }

std::vector<LevelStats> QMP::levelStats() const {
  std::vector<LevelStats> out;
  for (std::size_t k = 0; k < impl_->levels_.size(); ++k) {
    if (k < impl_->active_) {
      out.push_back(impl_->levels_[k]->stats());
    } else {
      out.emplace_back();
    }
  }
  return out;
}

}  // namespace qmp::planners
