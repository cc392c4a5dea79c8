#include "qmp/planners/graph_search.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace qmp::planners {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void GraphSearch::start(const Roadmap& graph, const GraphPoint& source) {
  graph_ = &graph;
  source_ = source;
  const std::size_t n = graph.vertexCount();
  if (stamp_.size() < n) {
    stamp_.resize(n, 0);
    dist_.resize(n, kInf);
    pred_.resize(n, kNone);
    settled_.resize(n, false);
    targetStamp_.resize(n, 0);
  }
  if (++generation_ == 0) {  // wrapped: clear the stamps once
    std::fill(stamp_.begin(), stamp_.end(), 0);
    std::fill(targetStamp_.begin(), targetStamp_.end(), 0);
    generation_ = 1;
  }
  heap_.clear();
  if (source.isVertex()) {
    relax(source.vertex, 0.0, kNone);
  } else {
    const auto& e = graph.edge(source.edge);
    relax(e.a, graph.offsetToA(source), kNone);
    relax(e.b, graph.offsetToB(source), kNone);
  }
}

void GraphSearch::relax(VertexId v, double d, VertexId pred) {
  if (!reached(v)) {
    stamp_[v] = generation_;
    dist_[v] = kInf;
    settled_[v] = false;
  }
  if (settled_[v] || d >= dist_[v]) return;
  dist_[v] = d;
  pred_[v] = pred;
  heap_.emplace_back(d, v);
  std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
}

template <typename Done>
void GraphSearch::dijkstra(Done done) {
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [d, v] = heap_.back();
    heap_.pop_back();
    if (settled_[v] || d > dist_[v]) continue;
    settled_[v] = true;
    if (done(v)) return;
    for (EdgeId e : graph_->incident(v)) {
      relax(graph_->other(e, v), d + (weights_ ? (*weights_)[e] : graph_->edge(e).length), v);
    }
  }
}

void GraphSearch::run(const Roadmap& graph, const GraphPoint& source,
                      const std::vector<GraphPoint>& targets, const std::vector<double>* weights) {
  start(graph, source);
  weights_ = weights;
  std::size_t remaining = 0;
  auto mark = [&](VertexId v) {
    if (targetStamp_[v] != generation_) {
      targetStamp_[v] = generation_;
      ++remaining;
    }
  };
  for (const auto& p : targets) {
    if (p.isVertex()) {
      mark(p.vertex);
    } else {
      mark(graph.edge(p.edge).a);
      mark(graph.edge(p.edge).b);
    }
  }
  if (remaining == 0) return;
  dijkstra([&](VertexId v) {
    if (targetStamp_[v] == generation_) --remaining;
    return remaining == 0;
  });
}

void GraphSearch::runAll(const Roadmap& graph, const GraphPoint& source) {
  start(graph, source);
  weights_ = nullptr;
  dijkstra([](VertexId) { return false; });
}

double GraphSearch::vertexDistance(VertexId v) const {
  return (v < stamp_.size() && reached(v) && settled_[v]) ? dist_[v] : kInf;
}

double GraphSearch::bestEnd(const GraphPoint& p, VertexId& end, bool& direct) const {
  direct = false;
  end = kNone;
  // Both points on the same edge (or the same vertex): the direct way.
  double best = kInf;
  if (!p.isVertex() && !source_.isVertex() && p.edge == source_.edge) {
    best = std::abs(p.t - source_.t) * graph_->edge(p.edge).length;
    direct = true;
  } else if (p.isVertex() && source_.isVertex() && p.vertex == source_.vertex) {
    direct = true;
    return 0.0;
  }
  if (p.isVertex()) {
    const double d = vertexDistance(p.vertex);
    if (d < best) {
      best = d;
      end = p.vertex;
      direct = false;
    }
    return best;
  }
  const auto& e = graph_->edge(p.edge);
  const double da = vertexDistance(e.a) + graph_->offsetToA(p);
  const double db = vertexDistance(e.b) + graph_->offsetToB(p);
  if (da < best) {
    best = da;
    end = e.a;
    direct = false;
  }
  if (db < best) {
    best = db;
    end = e.b;
    direct = false;
  }
  return best;
}

double GraphSearch::distance(const GraphPoint& p) const {
  VertexId end;
  bool direct;
  return bestEnd(p, end, direct);
}

void GraphSearch::route(const GraphPoint& p, std::vector<VertexId>& vertices) const {
  vertices.clear();
  VertexId end;
  bool direct;
  if (bestEnd(p, end, direct) == kInf || direct) return;
  for (VertexId v = end; v != kNone; v = pred_[v]) vertices.push_back(v);
  std::reverse(vertices.begin(), vertices.end());
  // A source vertex is the starting point itself, not a crossed vertex.
  if (source_.isVertex() && !vertices.empty() && vertices.front() == source_.vertex) {
    vertices.erase(vertices.begin());
  }
  // A target vertex is the end point itself.
  if (p.isVertex() && !vertices.empty() && vertices.back() == p.vertex) vertices.pop_back();
}

}  // namespace qmp::planners
