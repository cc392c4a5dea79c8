#include "qmp/planners/roadmap.h"

#include <utility>

namespace qmp::planners {

Roadmap::Roadmap(ompl::base::StateSpacePtr space) : space_(std::move(space)) {}

VertexId Roadmap::addVertex(const ompl::base::State* state, GraphPoint anchor) {
  const auto v = static_cast<VertexId>(states_.size());
  states_.emplace_back(*space_);
  space_->copyState(states_.back().get(), state);
  anchors_.push_back(anchor);
  incident_.emplace_back();
  parent_.push_back(v);
  rank_.push_back(0);
  return v;
}

EdgeId Roadmap::addEdge(VertexId a, VertexId b, double length) {
  const auto e = static_cast<EdgeId>(edges_.size());
  edges_.push_back({a, b, length});
  edgeLive_.push_back(true);
  incident_[a].push_back(e);
  if (b != a) incident_[b].push_back(e);
  ++liveEdges_;
  totalLength_ += length;
  unite(a, b);
  return e;
}

void Roadmap::removeEdge(EdgeId e) {
  if (!edgeLive_[e]) return;
  edgeLive_[e] = false;
  --liveEdges_;
  totalLength_ -= edges_[e].length;
  for (VertexId v : {edges_[e].a, edges_[e].b}) {
    auto& inc = incident_[v];
    for (std::size_t i = 0; i < inc.size(); ++i) {
      if (inc[i] == e) {
        inc[i] = inc.back();
        inc.pop_back();
        break;
      }
    }
  }
  rebuildComponents();
}

VertexId Roadmap::component(VertexId v) const {
  while (parent_[v] != v) {
    parent_[v] = parent_[parent_[v]];
    v = parent_[v];
  }
  return v;
}

VertexId Roadmap::component(const GraphPoint& p) const {
  return component(p.isVertex() ? p.vertex : edges_[p.edge].a);
}

void Roadmap::unite(VertexId a, VertexId b) {
  a = component(a);
  b = component(b);
  if (a == b) return;
  if (rank_[a] < rank_[b]) std::swap(a, b);
  parent_[b] = a;
  if (rank_[a] == rank_[b]) ++rank_[a];
}

void Roadmap::rebuildComponents() {
  for (VertexId v = 0; v < parent_.size(); ++v) {
    parent_[v] = v;
    rank_[v] = 0;
  }
  for (EdgeId e = 0; e < edges_.size(); ++e) {
    if (edgeLive_[e]) unite(edges_[e].a, edges_[e].b);
  }
}

GraphPoint Roadmap::sampleRVE(ompl::RNG& rng) const {
  const auto v = static_cast<VertexId>(rng.uniformInt(0, static_cast<int>(states_.size()) - 1));
  const auto& inc = incident_[v];
  if (inc.empty()) return GraphPoint::atVertex(v);
  const EdgeId e = inc[rng.uniformInt(0, static_cast<int>(inc.size()) - 1)];
  return GraphPoint::onEdge(e, rng.uniform01());
}

void Roadmap::pointState(const GraphPoint& p, ompl::base::State* out) const {
  if (p.isVertex()) {
    space_->copyState(out, state(p.vertex));
    return;
  }
  const Edge& e = edges_[p.edge];
  space_->interpolate(state(e.a), state(e.b), p.t, out);
}

}  // namespace qmp::planners
