// Lifting the lower solution path p_{k-1} into level k in several fibre
// orders, with side steps where a lift is blocked (docs/design.md).
#include <algorithm>
#include <limits>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "level.h"
#include "qmp/spaces/sampling.h"

namespace qmp::planners {
namespace ob = ompl::base;

namespace {
constexpr double kTiny = 1e-12;
}  // namespace

std::size_t Level::liftWaypoint(int order, std::size_t j, ob::State* c) const {
  // 0 fibre first, 1 fibre last, 2 together, 3 fibre last one real
  // coordinate at a time (see liftOrder).
  const Level& L = *lower_;
  const std::size_t n = L.pathVertices_.size() - 1;
  const auto& fibre = *quotient_.fibre();
  switch (order) {
    case 0:
      fibre.interpolate(fibreA_.get(), fibreB_.get(), 1.0, c);
      return j;
    case 1:
      fibre.interpolate(fibreA_.get(), fibreB_.get(), 0.0, c);
      return std::min(j + 1, n);
    case 2:
      fibre.interpolate(fibreA_.get(), fibreB_.get(),
                        L.pathLength_ > kTiny ? L.pathPrefix_[j + 1] / L.pathLength_ : 1.0, c);
      return j + 1;
    default: {
      fibre.interpolate(fibreA_.get(), fibreB_.get(), 0.0, c);
      using Real = ob::RealVectorStateSpace::StateType;
      const double* goal = fibreB_.as<Real>()->values;
      double* values = c->as<Real>()->values;
      for (std::size_t i = n; i <= j && i - n < fibre.getDimension(); ++i)
        values[i - n] = goal[i - n];
      return std::min(j + 1, n);
    }
  }
}

bool Level::axisOrderApplies() const {
  const auto& fibre = *quotient_.fibre();
  return settings_.liftFibreAxes && fibre.getType() == ob::STATE_SPACE_REAL_VECTOR &&
         !fibre.isCompound() && fibre.getDimension() >= 2;
}

bool Level::liftOrder(int order, const ob::PlannerTerminationCondition& ptc) {
  const auto& P = lower_->pathVertices_;
  const std::size_t n = P.size() - 1;
  quotient_.projectFibre(graph_.state(start_), fibreA_.get());
  const VertexId goal = goalAboveLowerPath();
  quotient_.projectFibre(graph_.state(goal), fibreB_.get());
  // Fibre first: rotate the fibre at the start, then follow the path.
  // Fibre last: follow the path with the start fibre, then move it.
  // Together: move the fibre along the path in proportion to its length.
  // Axes: as fibre last, then move the fibre's coordinates one by one.
  const std::size_t count =
      order == 2 ? n : (order == 3 ? n + quotient_.fibre()->getDimension() : n + 1);
  graph_.reserveMore(count + 1, count + 1);  // a side step or a blocked end adds one
  if (pendingNN_.size() + count + 1 > pendingNN_.capacity())
    pendingNN_.reserve(std::max(pendingNN_.size() + count + 1, 2 * pendingNN_.capacity()));
  VertexId prev = start_;
  GraphPoint prevAnchor = GraphPoint::atVertex(P[0]);
  unsigned blocked = 0;
  for (std::size_t j = 0; j < count; ++j) {
    if (ptc) return false;
    const std::size_t idx = liftWaypoint(order, j, fibreC_.get());
    const bool last = j + 1 == count;
    const ob::State* target = graph_.state(goal);
    double distance = -1.0;  // step() computes it
    if (!last) {
      quotient_.lift(lower_->graph_.state(P[idx]), fibreC_.get(), qNext_.get());
      target = qNext_.get();
      distance = si_->distance(graph_.state(prev), target);
      if (distance < kTiny) continue;
    }
    const GraphPoint targetAnchor = GraphPoint::atVertex(P[idx]);
    const auto [v, ok] =
        step(prev, target, prevAnchor, targetAnchor, last ? goal : kNone, true, distance);
    if (ok) {
      prev = v;
      prevAnchor = targetAnchor;
      continue;
    }
    // Blocked: side steps in the fibre near the blocking point.
    if (blocked++ >= settings_.maxSideStepPoints) return false;
    const GraphPoint blockAnchor = graph_.anchor(v);
    bool passed = false;
    for (unsigned t = 0; t < settings_.sideStepTries && !ptc && !passed; ++t) {
      quotient_.projectFibre(graph_.state(v), fibreD_.get());
      spaces::perturbInBall(*quotient_.fibre(), rng_, settings_.sideStepRadius, fibreD_.get());
      quotient_.project(graph_.state(v), base_.get());
      quotient_.lift(base_.get(), fibreD_.get(), qTmp_.get());
      if (!si_->isValid(qTmp_.get()) || !si_->checkMotion(graph_.state(v), qTmp_.get()) ||
          !si_->checkMotion(qTmp_.get(), target)) {
        continue;
      }
      const VertexId side = extend(v, qTmp_.get(), blockAnchor);
      if (last) {
        graph_.addEdge(side, goal, si_->distance(qTmp_.get(), target));
        prev = goal;
      } else {
        prev = extend(side, target, targetAnchor);
      }
      prevAnchor = targetAnchor;
      passed = true;
    }
    if (!passed) return false;
  }
  return connected();
}

void Level::liftLowerPath(const ob::PlannerTerminationCondition& ptc) {
  if (lower_ == nullptr || lower_->pathVertices_.empty()) return;
  // Orders 0, 1, 2 (and 3 on a real fibre of two or more coordinates); or
  // first the one that lifted the level below, then the others.
  const bool axes = axisOrderApplies();
  int first = settings_.liftOrderFromBelow ? lower_->stats_.liftOrder : -1;
  if (first == 3 && !axes) first = -1;
  int orders[4] = {0, 1, 2, 3};
  if (first > 0) std::rotate(orders, orders + first, orders + first + 1);
  for (int order : orders) {
    if (order == 3 && !axes) continue;
    if (connected() || ptc) break;
    ++stats_.lifts;
    if (liftOrder(order, ptc)) {
      ++stats_.liftsConnected;
      stats_.liftOrder = order;
    }
  }
  publish();
}

}  // namespace qmp::planners
