#include "level.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <typeinfo>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include "qmp/spaces/sampling.h"

namespace qmp::planners {
namespace ob = ompl::base;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = 1e-12;
}  // namespace

Level::Level(std::size_t index, ob::SpaceInformationPtr si, Level* lower,
             const QMPSettings& settings, ompl::RNG& rng, AtomicStats& progress)
    : index_(index),
      si_(std::move(si)),
      quotient_(si_->getStateSpace(), lower ? lower->si_->getStateSpace() : nullptr),
      lower_(lower),
      settings_(settings),
      rng_(rng),
      progress_(progress),
      graph_(si_->getStateSpace()),
      nn_(std::make_shared<ompl::NearestNeighborsGNATNoThreadSafety<VertexId>>()),
      qRand_(si_->getStateSpace()),
      qNext_(si_->getStateSpace()),
      qTmp_(si_->getStateSpace()),
      lastValid_(si_->getStateSpace()),
      fibreA_(quotient_.fibre()),
      fibreB_(quotient_.fibre()),
      fibreC_(quotient_.fibre()),
      fibreD_(quotient_.fibre()) {
  const auto& type = typeid(*si_->getStateSpace());
  plainRealVector_ =
      type == typeid(ob::RealVectorStateSpace) || type == typeid(spaces::BodyPointSpace);
  if (lower_ != nullptr) {
    base_ = spaces::OwnedState(lower_->si_->getStateSpace());
    restriction_ = std::make_unique<PathRestriction>(si_, lower_->si_, quotient_, rng_);
  }
  nn_->setDistanceFunction([this](const VertexId& a, const VertexId& b) {
    return si_->distance(graph_.state(a), graph_.state(b));
  });
}

void Level::beginQuery(const ob::State* start, const std::vector<const ob::State*>& goals,
                       const ob::PlannerTerminationCondition& ptc) {
  // On a fresh roadmap the first vertices have no one to connect to; on a
  // kept one they connect as a sample does.
  const bool fresh = graph_.vertexCount() == 0;
  const auto add = [&](const ob::State* state, GraphPoint anchor) {
    const VertexId v = graph_.addVertex(state, anchor);
    if (fresh) {
      addToNN(v);
    } else {
      connectNew(v, ptc);
    }
    return v;
  };
  start_ = add(start, lower_ ? GraphPoint::atVertex(lower_->start_) : GraphPoint{});
  goals_.clear();
  for (std::size_t j = 0; j < goals.size(); ++j) {
    goals_.push_back(
        add(goals[j], lower_ ? GraphPoint::atVertex(lower_->goals_[j]) : GraphPoint{}));
  }
  publish();
}

void Level::endQuery() {
  solved_ = false;
  pathVertices_.clear();
  pathEdges_.clear();
  pathPrefix_.clear();
  pathLength_ = 0.0;
  pathCost_ = 0.0;
  pathGoal_ = 0;
  pathSamples_ = 0;
  growsSincePath_ = 0;
  roadmapWork_ = 0.0;
  if (restriction_) restriction_->clear();
  restrictionResetDue_ = false;
}

bool Level::connected() const {
  for (VertexId g : goals_)
    if (graph_.sameComponent(start_, g)) return true;
  return false;
}

double Level::density() const {
  // An iteration of the restriction search counts as a sample of this
  // level, so that it costs this level its turn in the queue as a growth
  // does; otherwise a spurious lower path would starve the lower level
  // that could replace it.
  const auto n = static_cast<double>(graph_.vertexCount() + stats_.restrictionIterations);
  if (lower_ == nullptr) return n / std::max(si_->getSpaceMeasure(), kTiny);
  return n / (std::max(quotient_.fibreMeasure(), kTiny) *
              std::max(lower_->graph_.totalLength(), kTiny));
}

// Vertices reach the nearest-neighbour structure only when a query needs
// them: a level solved by lifting its lower path never queries it, and
// inserting the same vertices in the same order later builds the same
// structure, so the queries' answers do not change.
void Level::addToNN(VertexId v) { pendingNN_.push_back(v); }

void Level::flushNN() {
  for (VertexId v : pendingNN_) nn_->add(v);
  pendingNN_.clear();
}

void Level::publish() {
  progress_.vertices.store(graph_.vertexCount(), std::memory_order_relaxed);
  progress_.edges.store(graph_.edgeCount(), std::memory_order_relaxed);
}

LevelStats Level::stats() const {
  LevelStats s = stats_;
  s.vertices = graph_.vertexCount();
  s.edges = graph_.edgeCount();
  s.totalLength = graph_.totalLength();
  s.solved = solved_;
  if (restriction_ && restriction_->active() && !restrictionResetDue_) {
    s.restrictionStartReach = restriction_->startReach();
    s.restrictionGoalReach = restriction_->goalReach();
  }
  return s;
}

// --- sampling -------------------------------------------------------------

GraphPoint Level::sampleLowerPath() {
  ++pathSamples_;
  return lowerPathPoint(rng_.uniformReal(0.0, lower_->pathLength_));
}

GraphPoint Level::lowerPathPoint(double u) const {
  const Level& L = *lower_;
  if (L.pathEdges_.empty()) return GraphPoint::atVertex(L.pathVertices_.front());
  auto it = std::upper_bound(L.pathPrefix_.begin(), L.pathPrefix_.end(), u);
  std::size_t i = it == L.pathPrefix_.begin() ? 0 : std::size_t(it - L.pathPrefix_.begin()) - 1;
  i = std::min(i, L.pathEdges_.size() - 1);
  const double len = L.pathPrefix_[i + 1] - L.pathPrefix_[i];
  const double f = len > kTiny ? std::clamp((u - L.pathPrefix_[i]) / len, 0.0, 1.0) : 0.0;
  const EdgeId e = L.pathEdges_[i];
  const double t = L.graph_.edge(e).a == L.pathVertices_[i] ? f : 1.0 - f;
  return GraphPoint::onEdge(e, t);
}

GraphPoint Level::sampleBundle() {
  GraphPoint anchor;
  const double p =
      settings_.pathBias / (1.0 + static_cast<double>(pathSamples_) / settings_.pathBiasDecay);
  const bool onPath = lower_->solved_ && settings_.pathBias > 0.0 && rng_.uniform01() < p;
  anchor = onPath ? sampleLowerPath() : lower_->graph_.sampleRVE(rng_);
  lower_->graph_.pointState(anchor, base_.get());
  if (settings_.epsilon > 0.0) {
    spaces::perturbInBall(*lower_->si_->getStateSpace(), rng_, settings_.epsilon, base_.get());
  }
  spaces::sampleUniform(*quotient_.fibre(), rng_, fibreA_.get());
  quotient_.lift(base_.get(), fibreA_.get(), qRand_.get());
  return anchor;
}

// --- growing --------------------------------------------------------------

void Level::growRestriction() {
  ++stats_.restrictionIterations;
  const RestrictionSchedule& schedule = settings_.restriction;
  const std::size_t n = restriction_->iterations();
  const double extent = lower_->si_->getMaximumExtent();
  const double tube = schedule.tubeAt(n, settings_.epsilon, extent);
  const auto baseAt = [this](double s, ob::State* base) {
    lower_->graph_.pointState(lowerPathPoint(s * lower_->pathLength_), base);
  };
  // Approximate nearest nodes only once the tube spans the lower space.
  const bool full = schedule.fullAt(n, settings_.epsilon, extent);
  const double before = restriction_->work();
  const bool connected =
      restriction_->iterate(baseAt, tube, settings_.restrictionRange * si_->getMaximumExtent(),
                            full ? schedule.approximateNN : 0.0);
  stats_.restrictionWork += restriction_->work() - before;
  if (!connected) return;
  ++stats_.restrictionConnected;
  restriction_->solution(sectionStates_, sectionS_);
  VertexId prev = start_;
  for (std::size_t i = 0; i < sectionStates_.size(); ++i) {
    prev = extend(prev, sectionStates_[i], lowerPathPoint(sectionS_[i] * lower_->pathLength_));
  }
  const VertexId goal = goals_[restrictionGoal_];
  graph_.addEdge(prev, goal, si_->distance(graph_.state(prev), graph_.state(goal)));
  // A later search (after a failed certification) starts afresh.
  resetRestriction();
  publish();
}

void Level::resetRestriction() {
  restrictionGoal_ = lower_->pathGoal_;
  restrictionResetDue_ = true;
  roadmapWork_ = 0.0;
}

void Level::startRestriction() {
  if (!restrictionResetDue_) return;
  restriction_->reset(graph_.state(start_), graph_.state(goals_[restrictionGoal_]));
  restrictionResetDue_ = false;
}

bool Level::restrictionsTurn() {
  if (!restriction_ || !lower_->solved_ || lower_->pathVertices_.empty()) return false;
  // QMP* improves a level's path with its roadmap alone once it has one:
  // the restriction's sections are RRT-Connect paths, not shorter ones.
  if (optimal_ && solved_) return false;
  startRestriction();
  if (!restriction_->active()) return false;
  // The share diminishes with the iterations spent over one p_{k-1}, as
  // the paper's path bias does with its samples: a p_{k-1} without a
  // section leaves the roadmap more and more of the level's turns.
  const double share = settings_.restriction.shareAt(restriction_->iterations());
  if (!(share > 0.0)) return false;
  // By work: the roadmap goes once it is owed at least one unit of the
  // check work since the reset (its part below 1 - share); otherwise the
  // restriction does.
  const double total = restriction_->work() + roadmapWork_;
  return roadmapWork_ + 1.0 > (1.0 - share) * total;
}

void Level::onNewLowerPath(const ob::PlannerTerminationCondition& ptc) {
  ++stats_.lowerPaths;
  if (restriction_ && settings_.restriction.share > 0.0) {
    // The trees' states are valid whatever p_{k-1}; they stay unless the
    // new path ends at another goal.
    if ((restrictionResetDue_ || restriction_->active()) && restrictionGoal_ == lower_->pathGoal_) {
      // The trees stay; the tube and the share start over (a reset that is
      // still due starts them over anyway).
      if (!restrictionResetDue_) restriction_->rebase();
      roadmapWork_ = 0.0;
    } else {
      resetRestriction();
    }
  }
  if (settings_.liftPath) liftLowerPath(ptc);
}

void Level::grow(const ob::PlannerTerminationCondition& ptc) {
  ++growsSincePath_;
  if (restrictionsTurn()) {
    growRestriction();
    return;
  }
  ++stats_.samples;
  GraphPoint anchor;
  if (lower_ == nullptr) {
    spaces::sampleUniform(*si_->getStateSpace(), rng_, qRand_.get());
  } else {
    anchor = sampleBundle();
    // A thickened base can leave the lower free space; by the necessary
    // condition of nested robots (Theorem 1) the lift is then infeasible,
    // and the nested robot's check is the cheaper one.
    if (settings_.epsilon > 0.0) {
      addRoadmapWork(1.0);
      if (!lower_->si_->isValid(base_.get())) {
        ++stats_.invalidSamples;
        return;
      }
    }
  }
  if (!si_->satisfiesBounds(qRand_.get())) {
    ++stats_.invalidSamples;
    return;
  }
  addRoadmapWork(1.0);
  if (!si_->isValid(qRand_.get())) {
    ++stats_.invalidSamples;
    return;
  }
  connectNew(graph_.addVertex(qRand_.get(), anchor), ptc);
  publish();
}

void Level::connectNew(VertexId v, const ob::PlannerTerminationCondition& ptc) {
  neighbours(v);
  addToNN(v);
  for (const auto& [d, n] : ranked_) {
    (void)d;
    if (ptc) break;
    if (!settings_.connectWithinComponent && graph_.sameComponent(n, v)) continue;
    if (straightConnect()) {
      connectStraight(n, v, ptc);
    } else {
      connectAlongGraph(n, v);
    }
  }
}

unsigned Level::neighbourCount() const {
  if (!optimal_) return settings_.nearestNeighbors;
  // PRM*'s k(n) (Karaman and Frazzoli 2011), n counting the new vertex, as
  // OMPL's KStarStrategy counts it.
  const double n = static_cast<double>(graph_.vertexCount());
  const double d = std::max(1.0, static_cast<double>(si_->getStateDimension()));
  return static_cast<unsigned>(std::ceil(std::exp(1.0) * (1.0 + 1.0 / d) * std::log(n)));
}

void Level::neighbours(VertexId v) {
  ranked_.clear();
  flushNN();
  if (nn_->size() == 0) return;
  const unsigned R = neighbourCount();
  if (R == 0) return;
  const bool graphMetric = lower_ != nullptr && settings_.metric == Metric::Graph;
  const bool graphConnect = !straightConnect();
  nn_->nearestK(v, graphMetric ? settings_.candidateFactor * R : R, candidates_);
  if (!graphMetric && !graphConnect) {
    for (VertexId c : candidates_)
      ranked_.emplace_back(si_->distance(graph_.state(c), graph_.state(v)), c);
    return;
  }
  // One bounded Dijkstra on G_{k-1} from q_rand's anchor to all candidates.
  const Roadmap& lowerGraph = lower_->graph_;
  const GraphPoint& source = graph_.anchor(v);
  const VertexId comp = lowerGraph.component(source);
  targets_.clear();
  for (VertexId c : candidates_) {
    if (lowerGraph.component(graph_.anchor(c)) == comp) targets_.push_back(graph_.anchor(c));
  }
  lowerSearch_.run(lowerGraph, source, targets_);
  quotient_.projectFibre(graph_.state(v), fibreA_.get());
  const auto& fibre = *quotient_.fibre();
  for (VertexId c : candidates_) {
    const GraphPoint& a = graph_.anchor(c);
    if (lowerGraph.component(a) != comp) continue;
    const double dg = lowerSearch_.distance(a);
    if (dg == kInf) continue;
    double d;
    if (graphMetric) {
      quotient_.projectFibre(graph_.state(c), fibreB_.get());
      d = dg + fibre.distance(fibreA_.get(), fibreB_.get());
    } else {
      d = si_->distance(graph_.state(c), graph_.state(v));
    }
    ranked_.emplace_back(d, c);
  }
  const std::size_t keep = std::min<std::size_t>(R, ranked_.size());
  std::partial_sort(ranked_.begin(), ranked_.begin() + keep, ranked_.end());
  ranked_.resize(keep);
}

VertexId Level::extend(VertexId prev, const ob::State* state, GraphPoint anchor, double length) {
  if (length < 0.0) length = si_->distance(graph_.state(prev), state);
  const VertexId v = graph_.addVertex(state, anchor);
  addToNN(v);
  graph_.addEdge(prev, v, length);
  return v;
}

std::pair<VertexId, bool> Level::step(VertexId prev, const ob::State* target, GraphPoint prevAnchor,
                                      GraphPoint targetAnchor, VertexId existing, bool partial,
                                      double distance) {
  std::pair<ob::State*, double> lv{lastValid_.get(), 0.0};
  if (distance < 0.0) distance = si_->distance(graph_.state(prev), target);
  addRoadmapWork(segmentWork(graph_.state(prev), target, distance));
  if (si_->checkMotion(graph_.state(prev), target, lv)) {
    if (existing != kNone) {
      if (existing != prev) graph_.addEdge(prev, existing, distance);
      return {existing, true};
    }
    return {extend(prev, target, targetAnchor, distance), true};
  }
  ++stats_.rejectedEdges;
  // Algorithm 2: the edge grows up to the last valid configuration.
  if (partial && lv.second > kTiny) {
    const double reached = si_->distance(graph_.state(prev), lastValid_.get());
    if (reached > kTiny) {
      return {extend(prev, lastValid_.get(), between(prevAnchor, targetAnchor, lv.second), reached),
              false};
    }
  }
  return {prev, false};
}

double Level::segmentWork(const ob::State* a, const ob::State* b, double distance) const {
  const ob::StateSpace& space = *si_->getStateSpace();
  if (!plainRealVector_) return static_cast<double>(space.validSegmentCount(a, b));
  // StateSpace::validSegmentCount, which RealVectorStateSpace keeps, without
  // computing the distance again.
  return static_cast<double>(
      space.getValidSegmentCountFactor() *
      static_cast<unsigned>(std::ceil(distance / space.getLongestValidSegmentLength())));
}

void Level::connectStraight(VertexId from, VertexId to, const ob::PlannerTerminationCondition&) {
  // QMP* connects as PRM* does: an edge is the whole motion or nothing.
  step(from, graph_.state(to), graph_.anchor(from), graph_.anchor(to), to, !optimal_);
}

void Level::connectAlongGraph(VertexId from, VertexId to) {
  // lowerSearch_ holds the Dijkstra from `to`'s anchor (see neighbours()).
  const Roadmap& lowerGraph = lower_->graph_;
  const GraphPoint fromAnchor = graph_.anchor(from);
  const double total = lowerSearch_.distance(fromAnchor);
  if (total == kInf) return;
  lowerSearch_.route(fromAnchor, route_);
  std::reverse(route_.begin(), route_.end());  // now from `from` towards `to`
  quotient_.projectFibre(graph_.state(from), fibreA_.get());
  quotient_.projectFibre(graph_.state(to), fibreB_.get());
  VertexId prev = from;
  GraphPoint prevAnchor = fromAnchor;
  for (VertexId u : route_) {
    const double s = total > kTiny ? 1.0 - lowerSearch_.vertexDistance(u) / total : 0.0;
    quotient_.fibre()->interpolate(fibreA_.get(), fibreB_.get(), std::clamp(s, 0.0, 1.0),
                                   fibreC_.get());
    quotient_.lift(lowerGraph.state(u), fibreC_.get(), qNext_.get());
    const auto [v, ok] = step(prev, qNext_.get(), prevAnchor, GraphPoint::atVertex(u), kNone);
    if (!ok) return;
    prev = v;
    prevAnchor = GraphPoint::atVertex(u);
  }
  step(prev, graph_.state(to), prevAnchor, graph_.anchor(to), to);
}

EdgeId Level::edgeBetween(const Roadmap& g, VertexId a, VertexId b) const {
  EdgeId best = kNone;
  double bestLength = kInf;
  for (EdgeId e : g.incident(a)) {
    if (g.other(e, a) == b && g.edge(e).length < bestLength) {
      best = e;
      bestLength = g.edge(e).length;
    }
  }
  return best;
}

GraphPoint Level::between(const GraphPoint& p, const GraphPoint& q, double f) const {
  if (lower_ == nullptr || !p.valid() || !q.valid()) return p;
  const Roadmap& g = lower_->graph_;
  const GraphPoint nearer = f < 0.5 ? p : q;
  if (p.isVertex() && q.isVertex()) {
    if (p.vertex == q.vertex) return p;
    const EdgeId e = edgeBetween(g, p.vertex, q.vertex);
    if (e == kNone) return nearer;
    return GraphPoint::onEdge(e, g.edge(e).a == p.vertex ? f : 1.0 - f);
  }
  if (!p.isVertex() && q.isVertex()) {
    const auto& e = g.edge(p.edge);
    if (e.a != q.vertex && e.b != q.vertex) return nearer;
    const double tq = e.a == q.vertex ? 0.0 : 1.0;
    return GraphPoint::onEdge(p.edge, p.t + f * (tq - p.t));
  }
  if (p.isVertex() && !q.isVertex()) {
    const auto& e = g.edge(q.edge);
    if (e.a != p.vertex && e.b != p.vertex) return nearer;
    const double tp = e.a == p.vertex ? 0.0 : 1.0;
    return GraphPoint::onEdge(q.edge, tp + f * (q.t - tp));
  }
  if (p.edge != q.edge) return nearer;
  return GraphPoint::onEdge(p.edge, p.t + f * (q.t - p.t));
}

// --- solutions ------------------------------------------------------------

void Level::setMotionCost(MotionCost cost) {
  motionCost_ = std::move(cost);
  edgeCosts_.clear();
  forgetPathCost();
}

void Level::forgetPathCost() {
  if (!pathVertices_.empty()) pathCost_ = kInf;  // any path found next is new
}

bool Level::updatePath() {
  growsSincePath_ = 0;
  targets_.clear();
  for (VertexId g : goals_) targets_.push_back(GraphPoint::atVertex(g));
  const std::vector<double>* weights = nullptr;
  if (motionCost_) {
    for (auto e = static_cast<EdgeId>(edgeCosts_.size()); e < graph_.edgeIdBound(); ++e) {
      const auto& edge = graph_.edge(e);
      edgeCosts_.push_back(std::max(0.0, motionCost_(graph_.state(edge.a), graph_.state(edge.b))));
    }
    weights = &edgeCosts_;
  }
  selfSearch_.run(graph_, GraphPoint::atVertex(start_), targets_, weights);
  double d = kInf;
  std::size_t nearest = 0;
  for (std::size_t j = 0; j < goals_.size(); ++j) {
    const double dj = selfSearch_.distance(GraphPoint::atVertex(goals_[j]));
    if (dj < d) {
      d = dj;
      nearest = j;
    }
  }
  if (d == kInf) return false;
  const bool improved = pathVertices_.empty() || d < pathCost_ - 1e-9 * std::max(1.0, d);
  if (!improved) return false;
  const VertexId goal = goals_[nearest];
  pathGoal_ = nearest;
  selfSearch_.route(GraphPoint::atVertex(goal), route_);
  pathVertices_.clear();
  pathVertices_.reserve(route_.size() + 2);
  pathEdges_.reserve(route_.size() + 1);
  pathPrefix_.reserve(route_.size() + 2);
  pathVertices_.push_back(start_);
  pathVertices_.insert(pathVertices_.end(), route_.begin(), route_.end());
  if (goal != start_) pathVertices_.push_back(goal);
  pathEdges_.clear();
  pathPrefix_.assign(1, 0.0);
  for (std::size_t i = 0; i + 1 < pathVertices_.size(); ++i) {
    const EdgeId e = edgeBetween(graph_, pathVertices_[i], pathVertices_[i + 1]);
    pathEdges_.push_back(e);
    pathPrefix_.push_back(pathPrefix_.back() + graph_.edge(e).length);
  }
  // Without a motion cost the search's distance is the length (kept as
  // it was computed, so that the lower path's parameter is unchanged).
  pathLength_ = weights ? pathPrefix_.back() : d;
  pathCost_ = d;
  return true;
}

void Level::rejectPathSegment(std::size_t segment) {
  if (segment < pathEdges_.size()) graph_.removeEdge(pathEdges_[segment]);
  pathVertices_.clear();
  pathEdges_.clear();
  pathPrefix_.clear();
  pathLength_ = 0.0;
  pathCost_ = 0.0;
  solved_ = false;
  publish();
}

}  // namespace qmp::planners
