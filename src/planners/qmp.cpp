#include "qmp/planners/qmp.h"

#include <algorithm>
#include <sstream>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/util/Console.h>

#include "level.h"
#include "qmp/error.h"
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
  Impl(std::vector<ob::SpaceInformationPtr> spaces, const QMPSettings& settings)
      : spaces_(std::move(spaces)), settings_(settings) {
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
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc, QMP& planner);
  /// One OMPL_INFORM line per active level: where the samples went.
  void reportLevels(const QMP& planner) const;
  void exportData(ob::PlannerData& data) const;

  std::vector<ob::SpaceInformationPtr> spaces_;
  const QMPSettings& settings_;
  ompl::RNG rng_;
  std::vector<std::unique_ptr<AtomicStats>> progress_;
  std::vector<std::unique_ptr<Level>> levels_;
  std::vector<spaces::OwnedState> starts_, goals_;  // q^I_k, q^G_k
  std::size_t active_{0};
  bool initialised_{false};
  PathCertifier certifier_;
  mutable std::vector<spaces::OwnedState> exported_;

 private:
  ob::PlannerStatus initialise(QMP& planner);
  void activate(std::size_t k, const ob::PlannerTerminationCondition& ptc);
  /// Handles the newest level after it connected; true if the full robot
  /// now has a certified path.
  bool onConnected(const ob::PlannerTerminationCondition& ptc, QMP& planner);
  std::string levelName(std::size_t k) const {
    return "level " + std::to_string(k + 1) + " (" +
           spaces::describeSpace(*spaces_[k]->getStateSpace()) + ")";
  }
};

ob::PlannerStatus QMP::Impl::initialise(QMP& planner) {
  const auto& pdef = planner.getProblemDefinition();
  const std::size_t K = spaces_.size();
  const ob::State* start = pdef->getStartState(0);
  const ob::State* goal = nullptr;
  const ob::Goal* g = pdef->getGoal().get();
  if (const auto* gs = dynamic_cast<const ob::GoalState*>(g)) {
    goal = gs->getState();
  } else if (const auto* gss = dynamic_cast<const ob::GoalStates*>(g)) {
    if (gss->getStateCount() > 0) goal = gss->getState(0);
  }
  if (goal == nullptr) {
    planner.failureReason_ = "QMP needs a goal state (GoalState or GoalStates)";
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  starts_.resize(K);
  goals_.resize(K);
  for (std::size_t k = K; k-- > 0;) {
    starts_[k] = spaces::OwnedState(spaces_[k]->getStateSpace());
    goals_[k] = spaces::OwnedState(spaces_[k]->getStateSpace());
    if (k + 1 == K) {
      spaces_[k]->copyState(starts_[k].get(), start);
      spaces_[k]->copyState(goals_[k].get(), goal);
    } else {
      const auto& q = levels_[k + 1]->quotient();
      q.project(starts_[k + 1].get(), starts_[k].get());
      q.project(goals_[k + 1].get(), goals_[k].get());
    }
  }
  for (std::size_t k = K; k-- > 0;) {
    const bool top = k + 1 == K;
    const auto& si = spaces_[k];
    if (!si->satisfiesBounds(starts_[k].get()) || !si->isValid(starts_[k].get())) {
      planner.failureReason_ =
          top ? "start state is invalid (out of bounds or in collision)"
              : "start projected onto " + levelName(k) +
                    " is invalid: the nested robot collides, so the levels do not nest";
      return ob::PlannerStatus::INVALID_START;
    }
    if (!si->satisfiesBounds(goals_[k].get()) || !si->isValid(goals_[k].get())) {
      planner.failureReason_ =
          top ? "goal state is invalid (out of bounds or in collision)"
              : "goal projected onto " + levelName(k) +
                    " is invalid: the nested robot collides, so the levels do not nest";
      return ob::PlannerStatus::INVALID_GOAL;
    }
  }
  initialised_ = true;
  return ob::PlannerStatus::UNKNOWN;
}

void QMP::Impl::activate(std::size_t k, const ob::PlannerTerminationCondition& ptc) {
  levels_[k]->init(starts_[k].get(), goals_[k].get());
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
      OMPL_INFORM("%s: %s solved with %zu vertices", planner.getName().c_str(),
                  levelName(active_ - 1).c_str(), L.graph().vertexCount());
      activate(active_, ptc);
      continue;
    }
    // The full robot: re-validate the path before anyone sees it.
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
    if (failed < 0 && certifier_) failed = certifier_(*path);
    if (failed >= 0) {
      OMPL_WARN("%s: path segment %d failed the re-check; removing it and searching on",
                planner.getName().c_str(), failed);
      L.rejectPathSegment(static_cast<std::size_t>(failed));
      return false;
    }
    L.setSolved(true);
    planner.getProblemDefinition()->addSolutionPath(path, false, 0.0, planner.getName());
    return true;
  }
  return false;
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

ob::PlannerStatus QMP::Impl::solve(const ob::PlannerTerminationCondition& ptc, QMP& planner) {
  planner.failureReason_.clear();
  if (!initialised_) {
    const auto status = initialise(planner);
    if (status != ob::PlannerStatus::UNKNOWN) return status;
    activate(0, ptc);
  }
  if (levels_.back()->solved()) return ob::PlannerStatus::EXACT_SOLUTION;
  if (onConnected(ptc, planner)) return ob::PlannerStatus::EXACT_SOLUTION;
  while (!ptc) {
    Level* best = nullptr;
    double bestDensity = 0.0;
    for (std::size_t k = 0; k < active_; ++k) {
      double d = levels_[k]->density();
      if (k + 1 < active_ && levels_[k]->solved()) d *= settings_.solvedLevelWeight;
      if (best == nullptr || d < bestDensity) {
        best = levels_[k].get();
        bestDensity = d;
      }
    }
    best->grow(ptc);
    const std::size_t k = best->index();
    // A solved lower level whose shortest path improved lifts it again.
    if (k + 1 < active_ && best->growsSincePathUpdate() >= settings_.pathRefreshInterval &&
        best->updatePath() && !levels_[k + 1]->solved()) {
      levels_[k + 1]->onNewLowerPath(ptc);
    }
    if (onConnected(ptc, planner)) {
      reportLevels(planner);
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
  }
  reportLevels(planner);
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
      if (top && v == 0) {
        index[v] = data.addStartVertex(pv);
      } else if (top && v == 1) {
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

namespace {
Metric parseMetric(const std::string& s) {
  if (s == "graph") return Metric::Graph;
  if (s == "plain") return Metric::Plain;
  throw InputError("QMP parameter metric: unknown value '" + s + "' (known: graph, plain)");
}
ConnectStrategy parseConnect(const std::string& s) {
  if (s == "graph") return ConnectStrategy::Graph;
  if (s == "straight") return ConnectStrategy::Straight;
  throw InputError("QMP parameter connect: unknown value '" + s + "' (known: graph, straight)");
}
ShareOf parseShareOf(const std::string& s) {
  if (s == "work") return ShareOf::Work;
  if (s == "turns") return ShareOf::Turns;
  throw InputError("QMP parameter restriction_share_of: unknown value '" + s +
                   "' (known: work, turns)");
}
}  // namespace

QMP::QMP(std::vector<ob::SpaceInformationPtr> levels, const std::string& name)
    : ob::Planner(levels.empty() ? nullptr : levels.back(), name) {
  if (levels.empty()) throw InputError("QMP needs at least one level");
  specs_.recognizedGoal = ob::GOAL_STATE;
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = false;
  impl_ = std::make_unique<Impl>(std::move(levels), settings_);

  auto& p = params();
  p.declareParam<unsigned>(
      "nearest_neighbors", [this](unsigned v) { settings_.nearestNeighbors = std::max(1u, v); },
      [this] { return settings_.nearestNeighbors; });
  p.declareParam<std::string>(
      "metric", [this](std::string v) { settings_.metric = parseMetric(v); },
      [this] { return std::string(settings_.metric == Metric::Graph ? "graph" : "plain"); });
  p.declareParam<std::string>(
      "restriction_share_of",
      [this](std::string v) { settings_.restrictionShareOf = parseShareOf(v); },
      [this] {
        return std::string(settings_.restrictionShareOf == ShareOf::Work ? "work" : "turns");
      });
  p.declareParam<std::string>(
      "connect", [this](std::string v) { settings_.connect = parseConnect(v); },
      [this] {
        return std::string(settings_.connect == ConnectStrategy::Graph ? "graph" : "straight");
      });
  p.declareParam<double>(
      "path_bias", [this](double v) { settings_.pathBias = std::clamp(v, 0.0, 1.0); },
      [this] { return settings_.pathBias; });
  p.declareParam<double>(
      "path_bias_decay", [this](double v) { settings_.pathBiasDecay = std::max(1e-9, v); },
      [this] { return settings_.pathBiasDecay; });
  p.declareParam<double>(
      "restriction_share",
      [this](double v) { settings_.restrictionShare = std::clamp(v, 0.0, 1.0); },
      [this] { return settings_.restrictionShare; });
  p.declareParam<bool>(
      "restriction_decay_after_widening",
      [this](bool v) { settings_.restrictionDecayAfterWidening = v; },
      [this] { return settings_.restrictionDecayAfterWidening; });
  p.declareParam<double>(
      "restriction_range",
      [this](double v) { settings_.restrictionRange = std::clamp(v, 1e-6, 1.0); },
      [this] { return settings_.restrictionRange; });
  p.declareParam<double>(
      "restriction_approximate_nn",
      [this](double v) { settings_.restrictionApproximateNN = std::clamp(v, 0.0, 1.0); },
      [this] { return settings_.restrictionApproximateNN; });
  p.declareParam<double>(
      "restriction_tube", [this](double v) { settings_.restrictionTube = v; },
      [this] { return settings_.restrictionTube; });
  p.declareParam<double>(
      "restriction_decay", [this](double v) { settings_.restrictionDecay = std::max(1.0, v); },
      [this] { return settings_.restrictionDecay; });
  p.declareParam<unsigned>(
      "restriction_widen", [this](unsigned v) { settings_.restrictionWiden = v; },
      [this] { return settings_.restrictionWiden; });
  p.declareParam<bool>(
      "restriction_keep_trees", [this](bool v) { settings_.restrictionKeepTrees = v; },
      [this] { return settings_.restrictionKeepTrees; });
  p.declareParam<bool>(
      "restriction_connect_from_last", [this](bool v) { settings_.restrictionConnectFromLast = v; },
      [this] { return settings_.restrictionConnectFromLast; });
  p.declareParam<double>(
      "solved_level_weight", [this](double v) { settings_.solvedLevelWeight = std::max(1e-6, v); },
      [this] { return settings_.solvedLevelWeight; });
  p.declareParam<double>(
      "path_bias_floor", [this](double v) { settings_.pathBiasFloor = std::clamp(v, 0.0, 1.0); },
      [this] { return settings_.pathBiasFloor; });
  p.declareParam<double>(
      "path_epsilon", [this](double v) { settings_.pathEpsilon = v; },
      [this] { return settings_.pathEpsilon; });
  p.declareParam<double>(
      "epsilon", [this](double v) { settings_.epsilon = std::max(0.0, v); },
      [this] { return settings_.epsilon; });
  p.declareParam<bool>(
      "lift_path", [this](bool v) { settings_.liftPath = v; },
      [this] { return settings_.liftPath; });
  p.declareParam<unsigned>(
      "side_step_tries", [this](unsigned v) { settings_.sideStepTries = v; },
      [this] { return settings_.sideStepTries; });
  p.declareParam<double>(
      "side_step_radius", [this](double v) { settings_.sideStepRadius = std::max(0.0, v); },
      [this] { return settings_.sideStepRadius; });
  p.declareParam<unsigned>(
      "side_step_points", [this](unsigned v) { settings_.maxSideStepPoints = v; },
      [this] { return settings_.maxSideStepPoints; });
  p.declareParam<bool>(
      "connect_within_component", [this](bool v) { settings_.connectWithinComponent = v; },
      [this] { return settings_.connectWithinComponent; });

  for (std::size_t k = 0; k < impl_->spaces_.size(); ++k) {
    const std::string prefix = "level" + std::to_string(k + 1);
    AtomicStats* s = impl_->progress_[k].get();
    addPlannerProgressProperty(prefix + " vertices INTEGER",
                               [s] { return std::to_string(s->vertices.load()); });
    addPlannerProgressProperty(prefix + " edges INTEGER",
                               [s] { return std::to_string(s->edges.load()); });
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

ob::PlannerStatus QMP::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  return impl_->solve(ptc, *this);
}

void QMP::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  impl_->exportData(data);
}

void QMP::setPathCertifier(PathCertifier certifier) { impl_->certifier_ = std::move(certifier); }

void QMP::setSeed(std::uint_fast32_t seed) { impl_->rng_.setLocalSeed(seed); }

std::size_t QMP::levelCount() const { return impl_->spaces_.size(); }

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
