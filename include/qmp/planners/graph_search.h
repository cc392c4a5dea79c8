/// @file
/// @brief Shortest paths on a roadmap between points that lie on its
/// vertices or edges: the d_G of the graph metric and the route of the
/// graph connect.
///
/// Design (one query, not one Dijkstra per candidate): a query runs ONE
/// Dijkstra from the source point and stops as soon as every target point's
/// edge ends are settled, so the R re-ranked candidates cost one bounded
/// search. Scratch arrays are stamped with a generation counter instead of
/// being cleared, so a query allocates nothing once the arrays have grown
/// to the roadmap's size.
#pragma once

#include <vector>

#include "qmp/planners/roadmap.h"

namespace qmp::planners {

class GraphSearch {
 public:
  /// Runs Dijkstra on `graph` from `source` until the ends of all
  /// `targets` are settled (or the source's component is exhausted).
  /// `weights`, if given, are the edges' costs by EdgeId (non-negative, at
  /// least edgeIdBound() of them) in place of their lengths; points on an
  /// edge are then still placed by length, so give vertices as the source
  /// and targets.
  void run(const Roadmap& graph, const GraphPoint& source, const std::vector<GraphPoint>& targets,
           const std::vector<double>* weights = nullptr);
  /// Same, to every vertex of the source's component.
  void runAll(const Roadmap& graph, const GraphPoint& source);

  /// d_G(source, p); +infinity if unreachable. Valid after run().
  double distance(const GraphPoint& p) const;
  /// The vertices crossed strictly between the source and p, in order from
  /// the source. Empty when the shortest route stays on a common edge.
  void route(const GraphPoint& p, std::vector<VertexId>& vertices) const;

  double vertexDistance(VertexId v) const;

 private:
  const Roadmap* graph_{nullptr};
  const std::vector<double>* weights_{nullptr};
  GraphPoint source_;
  std::uint32_t generation_{0};
  std::vector<std::uint32_t> stamp_;
  std::vector<double> dist_;
  std::vector<VertexId> pred_;  // kNone: reached straight from the source
  std::vector<bool> settled_;
  std::vector<std::uint32_t> targetStamp_;
  std::vector<std::pair<double, VertexId>> heap_;

  void start(const Roadmap& graph, const GraphPoint& source);
  void relax(VertexId v, double d, VertexId pred);
  bool reached(VertexId v) const { return stamp_[v] == generation_; }
  /// Best way to reach p: which end of p's edge (or p itself) and the cost.
  double bestEnd(const GraphPoint& p, VertexId& end, bool& direct) const;
  template <typename Done>
  void dijkstra(Done done);
};

}  // namespace qmp::planners
