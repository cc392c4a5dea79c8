/// @file
/// @brief The roadmap G_k of one level: vertices that own their states,
/// edges that store their length, union-find components, and
/// Random-Vertex-Edge sampling drawn in place.
///
/// Storage is arena-style: vertices and edges are integer indices into
/// vectors. The states of a RealVectorStateSpace live in blocks of the
/// roadmap's own (one allocation per block, not per vertex); those of other
/// spaces are allocated once each, when their vertex is added. The incident
/// edges of all vertices share one pool, so adding an edge allocates
/// nothing but the pool's amortised growth.
/// Every vertex of a level k > 1 also records its anchor, the point of the
/// lower roadmap G_{k-1} that its base configuration was drawn from (a
/// vertex, or a fraction t along an edge); the graph metric and the graph
/// connect work on anchors.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/base/StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/spaces/owned_state.h"

namespace qmp::planners {

using VertexId = std::uint32_t;
using EdgeId = std::uint32_t;
inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// A point on a roadmap: a vertex, or the point at fraction t along an edge
/// (t = 0 at the edge's `a` end).
struct GraphPoint {
  VertexId vertex{kNone};
  EdgeId edge{kNone};
  double t{0.0};

  static GraphPoint atVertex(VertexId v) { return {v, kNone, 0.0}; }
  static GraphPoint onEdge(EdgeId e, double t) { return {kNone, e, t}; }
  bool valid() const { return vertex != kNone || edge != kNone; }
  bool isVertex() const { return vertex != kNone; }
};

/// The edges incident to one vertex: a view into the roadmap's pool, valid
/// until the next addEdge or removeEdge.
class EdgeRange {
 public:
  EdgeRange(const std::uint32_t* first, std::size_t size) : first_(first), size_(size) {}
  const std::uint32_t* begin() const { return first_; }
  const std::uint32_t* end() const { return first_ + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::uint32_t operator[](std::size_t i) const { return first_[i]; }

 private:
  const std::uint32_t* first_;
  std::size_t size_;
};

class Roadmap {
 public:
  struct Edge {
    VertexId a, b;
    double length;
  };

  explicit Roadmap(ompl::base::StateSpacePtr space);
  ~Roadmap();
  Roadmap(Roadmap&&) noexcept;
  Roadmap& operator=(Roadmap&&) noexcept;
  Roadmap(const Roadmap&) = delete;
  Roadmap& operator=(const Roadmap&) = delete;

  /// Adds a vertex owning a fresh copy of `state`.
  VertexId addVertex(const ompl::base::State* state, GraphPoint anchor = {});
  EdgeId addEdge(VertexId a, VertexId b, double length);
  /// Room for `vertices` more vertices and `edges` more edges (capacities
  /// still grow geometrically, so repeated calls cost amortised O(1)).
  void reserveMore(std::size_t vertices, std::size_t edges);
  /// Takes an edge out of the graph (a path through it failed a re-check);
  /// components are rebuilt.
  void removeEdge(EdgeId e);

  std::size_t vertexCount() const { return states_.size(); }
  std::size_t edgeCount() const { return liveEdges_; }
  /// One past the largest EdgeId handed out (removed edges included).
  std::size_t edgeIdBound() const { return edges_.size(); }
  /// L_k: the sum of all edge lengths.
  double totalLength() const { return totalLength_; }

  const ompl::base::State* state(VertexId v) const { return states_[v]; }
  const GraphPoint& anchor(VertexId v) const { return anchors_[v]; }
  const Edge& edge(EdgeId e) const { return edges_[e]; }
  EdgeRange incident(VertexId v) const {
    const Slot& s = slots_[v];
    return {incidentPool_.data() + s.offset, s.size};
  }
  VertexId other(EdgeId e, VertexId v) const {
    return edges_[e].a == v ? edges_[e].b : edges_[e].a;
  }
  const ompl::base::StateSpacePtr& space() const { return space_; }

  /// Union-find representative (with path halving).
  VertexId component(VertexId v) const;
  bool sameComponent(VertexId a, VertexId b) const { return component(a) == component(b); }
  /// Component of a point (of either end of its edge: both are connected).
  VertexId component(const GraphPoint& p) const;

  /// Random-Vertex-Edge sampling: a uniform vertex, a uniform incident
  /// edge, a uniform point on that edge. O(1), no copy of the graph. A
  /// vertex without edges is returned as itself.
  GraphPoint sampleRVE(ompl::RNG& rng) const;

  /// The state of a graph point (interpolated along its edge).
  void pointState(const GraphPoint& p, ompl::base::State* out) const;
  /// Distance from a point to the `a` and `b` ends of its edge (0 for a vertex).
  double offsetToA(const GraphPoint& p) const {
    return p.isVertex() ? 0.0 : p.t * edges_[p.edge].length;
  }
  double offsetToB(const GraphPoint& p) const {
    return p.isVertex() ? 0.0 : (1.0 - p.t) * edges_[p.edge].length;
  }

 private:
  /// Where a vertex's incident edges lie in incidentPool_.
  struct Slot {
    std::uint32_t offset{0}, size{0}, capacity{0};
  };
  /// Blocks of RealVectorStateSpace states with their coordinates.
  struct RealBlocks;

  ompl::base::StateSpacePtr space_;
  std::vector<ompl::base::State*> states_;  // owned by owned_ or real_
  std::vector<spaces::OwnedState> owned_;   // spaces other than RealVectorStateSpace
  std::unique_ptr<RealBlocks> real_;        // RealVectorStateSpace
  std::vector<GraphPoint> anchors_;
  std::vector<Slot> slots_;
  std::vector<EdgeId> incidentPool_;
  std::vector<Edge> edges_;
  std::vector<bool> edgeLive_;
  mutable std::vector<VertexId> parent_;
  std::vector<std::uint32_t> rank_;
  std::size_t liveEdges_{0};
  double totalLength_{0.0};

  ompl::base::State* newState();
  void addIncident(VertexId v, EdgeId e);
  void unite(VertexId a, VertexId b);
  void rebuildComponents();
};

}  // namespace qmp::planners
