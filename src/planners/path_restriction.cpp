#include "path_restriction.h"

#include <algorithm>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>

#include "qmp/spaces/sampling.h"

namespace qmp::planners {
namespace ob = ompl::base;

PathRestriction::PathRestriction(ob::SpaceInformationPtr si, ob::SpaceInformationPtr lowerSi,
                                 const spaces::QuotientSpace& quotient, ompl::RNG& rng)
    : si_(std::move(si)),
      lowerSi_(std::move(lowerSi)),
      quotient_(quotient),
      rng_(rng),
      qRand_(si_->getStateSpace()),
      qNew_(si_->getStateSpace()),
      base_(lowerSi_->getStateSpace()),
      fibre_(quotient_.fibre()) {
  const auto distance = [this](const std::size_t& a, const std::size_t& b) {
    return si_->distance(state(a), state(b));
  };
  for (int t = 0; t < 2; ++t) {
    trees_[t] = std::make_shared<ompl::NearestNeighborsGNATNoThreadSafety<std::size_t>>();
    approxTrees_[t] = std::make_shared<ompl::NearestNeighborsSqrtApprox<std::size_t>>();
    trees_[t]->setDistanceFunction(distance);
    approxTrees_[t]->setDistanceFunction(distance);
  }
}

PathRestriction::~PathRestriction() = default;

std::size_t PathRestriction::addNode(const ob::State* q, std::size_t parent, double s, int tree) {
  const std::size_t i = count_++;
  if (i == states_.size()) {
    states_.emplace_back(si_->getStateSpace());
    parent_.push_back(0);
    s_.push_back(0.0);
  }
  si_->copyState(states_[i].get(), q);
  parent_[i] = parent;
  s_[i] = s;
  trees_[tree]->add(i);
  approxTrees_[tree]->add(i);
  reach_[tree] = tree == 0 ? std::max(reach_[0], s) : std::min(reach_[1], s);
  return i;
}

void PathRestriction::rebase() {
  iterations_ = 0;
  work_ = 0.0;
  reach_[0] = 0.0;
  reach_[1] = 1.0;
}

void PathRestriction::clear() {
  rebase();
  count_ = 0;
  for (int t = 0; t < 2; ++t) {
    trees_[t]->clear();
    approxTrees_[t]->clear();
  }
}

void PathRestriction::reset(const ob::State* start, const ob::State* goal) {
  clear();
  addNode(start, kQuery, 0.0, 0);
  addNode(goal, kQuery, 1.0, 1);
  grow_ = 0;
}

PathRestriction::Extension PathRestriction::extend(int tree, const ob::State* target,
                                                   double sTarget, std::size_t& added,
                                                   std::size_t from) {
  query_ = target;
  std::size_t near = from;
  if (near == kQuery) {
    const bool approximate = approximateNN_ > 0.0 && rng_.uniform01() < approximateNN_;
    near = (approximate ? approxTrees_[tree] : trees_[tree])->nearest(kQuery);
  }
  const double d = si_->distance(state(near), target);
  double f = 1.0;
  if (d > range_) f = range_ / d;
  const ob::State* next = target;
  if (f < 1.0) {
    si_->getStateSpace()->interpolate(state(near), target, f, qNew_.get());
    next = qNew_.get();
  }
  if (!si_->satisfiesBounds(next)) return Extension::Trapped;
  work_ += 1.0;
  if (!si_->isValid(next)) return Extension::Trapped;
  work_ += static_cast<double>(si_->getStateSpace()->validSegmentCount(state(near), next));
  if (!si_->checkMotion(state(near), next)) return Extension::Trapped;
  added = addNode(next, near, s_[near] + f * (sTarget - s_[near]), tree);
  return f < 1.0 ? Extension::Advanced : Extension::Reached;
}

bool PathRestriction::iterate(const BaseAt& baseAt, double tube, double range,
                              double approximateNN) {
  range_ = range;
  approximateNN_ = approximateNN;
  ++iterations_;
  const double s = rng_.uniform01();
  baseAt(s, base_.get());
  if (tube > 0.0) {
    spaces::perturbInBall(*lowerSi_->getStateSpace(), rng_, tube, base_.get());
    // Theorem 1: a base outside the lower free space cannot lift.
    if (!lowerSi_->satisfiesBounds(base_.get())) return false;
    work_ += 1.0;
    if (!lowerSi_->isValid(base_.get())) return false;
  }
  spaces::sampleUniform(*quotient_.fibre(), rng_, fibre_.get());
  quotient_.lift(base_.get(), fibre_.get(), qRand_.get());

  const int a = grow_, b = 1 - grow_;
  grow_ = b;
  std::size_t added = 0;
  if (extend(a, qRand_.get(), s, added) == Extension::Trapped) return false;
  // Greedy connection of the other tree towards the new node; the node's
  // state is stable storage, unlike qNew_, which extend() overwrites.
  const std::size_t target = added;
  Extension e = Extension::Advanced;
  std::size_t reached = 0;
  std::size_t from = kQuery;  // the first step goes from tree b's nearest node
  while (e == Extension::Advanced) {
    e = extend(b, states_[target].get(), s_[target], reached, from);
    from = reached;
  }
  if (e != Extension::Reached) return false;
  meetA_ = a == 0 ? target : reached;
  meetB_ = a == 0 ? reached : target;
  return true;
}

void PathRestriction::solution(std::vector<const ob::State*>& states,
                               std::vector<double>& s) const {
  states.clear();
  s.clear();
  // The start tree from the meeting node back to its root, reversed.
  for (std::size_t i = meetA_; parent_[i] != kQuery; i = parent_[i]) {
    states.push_back(states_[i].get());
    s.push_back(s_[i]);
  }
  std::reverse(states.begin(), states.end());
  std::reverse(s.begin(), s.end());
  // The goal tree after its meeting node (the same state as meetA_) up to
  // its root, which is the goal itself.
  if (parent_[meetB_] == kQuery && !states.empty()) {
    states.pop_back();  // meetA_ reached the goal
    s.pop_back();
  }
  for (std::size_t i = parent_[meetB_]; i != kQuery && parent_[i] != kQuery; i = parent_[i]) {
    states.push_back(states_[i].get());
    s.push_back(s_[i]);
  }
}

}  // namespace qmp::planners
