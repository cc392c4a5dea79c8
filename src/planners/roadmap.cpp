#include "qmp/planners/roadmap.h"

#include <algorithm>
#include <typeinfo>
#include <utility>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "qmp/spaces/quotient_space.h"

namespace qmp::planners {

namespace {

/// Spaces whose states are exactly RealVectorStateSpace::StateType, and
/// whose allocState is RealVectorStateSpace's.
bool plainRealVector(const ompl::base::StateSpace& space) {
  const auto& type = typeid(space);
  return (type == typeid(ompl::base::RealVectorStateSpace) ||
          type == typeid(spaces::BodyPointSpace)) &&
         space.getDimension() > 0;
}

}  // namespace

struct Roadmap::RealBlocks {
  using RealState = ompl::base::RealVectorStateSpace::StateType;
  static constexpr std::size_t kFirst = 16, kLargest = 1024;  // states per block

  explicit RealBlocks(unsigned n) : dimension(n) {}

  ompl::base::State* next() {
    if (used == capacity) {
      capacity = capacity == 0 ? kFirst : std::min(2 * capacity, kLargest);
      states.push_back(std::make_unique<RealState[]>(capacity));
      // Uninitialised: every state is written by copyState before use.
      values.push_back(std::unique_ptr<double[]>(new double[capacity * dimension]));
      used = 0;
    }
    RealState* s = &states.back()[used];
    s->values = values.back().get() + used * dimension;
    ++used;
    return s;
  }

  unsigned dimension;
  std::vector<std::unique_ptr<RealState[]>> states;
  std::vector<std::unique_ptr<double[]>> values;
  std::size_t used{0}, capacity{0};  // of the last block
};

Roadmap::Roadmap(ompl::base::StateSpacePtr space) : space_(std::move(space)) {
  if (plainRealVector(*space_)) real_ = std::make_unique<RealBlocks>(space_->getDimension());
}

Roadmap::~Roadmap() = default;
Roadmap::Roadmap(Roadmap&&) noexcept = default;
Roadmap& Roadmap::operator=(Roadmap&&) noexcept = default;

ompl::base::State* Roadmap::newState() {
  if (real_) return real_->next();
  owned_.emplace_back(*space_);
  return owned_.back().get();
}

VertexId Roadmap::addVertex(const ompl::base::State* state, GraphPoint anchor) {
  const auto v = static_cast<VertexId>(states_.size());
  ompl::base::State* copy = newState();
  space_->copyState(copy, state);
  states_.push_back(copy);
  anchors_.push_back(anchor);
  slots_.emplace_back();
  parent_.push_back(v);
  rank_.push_back(0);
  return v;
}

namespace {
template <typename V>
void reserveFor(V& v, std::size_t more) {
  const std::size_t need = v.size() + more;
  if (need > v.capacity()) v.reserve(std::max(need, 2 * v.capacity()));
}
}  // namespace

void Roadmap::reserveMore(std::size_t vertices, std::size_t edges) {
  reserveFor(states_, vertices);
  if (!real_) reserveFor(owned_, vertices);
  reserveFor(anchors_, vertices);
  reserveFor(slots_, vertices);
  reserveFor(parent_, vertices);
  reserveFor(rank_, vertices);
  reserveFor(edges_, edges);
  reserveFor(edgeLive_, edges);
  reserveFor(incidentPool_, 2 * edges);
}

void Roadmap::addIncident(VertexId v, EdgeId e) {
  Slot& s = slots_[v];
  if (s.size == s.capacity) {
    const std::uint32_t capacity = s.capacity == 0 ? 2 : 2 * s.capacity;
    const auto end = static_cast<std::uint32_t>(incidentPool_.size());
    if (s.capacity > 0 && s.offset + s.capacity == end) {
      incidentPool_.resize(s.offset + capacity);  // the last slot grows in place
    } else {
      incidentPool_.resize(end + capacity);
      std::copy_n(incidentPool_.begin() + s.offset, s.size, incidentPool_.begin() + end);
      s.offset = end;
    }
    s.capacity = capacity;
  }
  incidentPool_[s.offset + s.size++] = e;
}

EdgeId Roadmap::addEdge(VertexId a, VertexId b, double length) {
  const auto e = static_cast<EdgeId>(edges_.size());
  edges_.push_back({a, b, length});
  edgeLive_.push_back(true);
  addIncident(a, e);
  if (b != a) addIncident(b, e);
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
    Slot& s = slots_[v];
    EdgeId* inc = incidentPool_.data() + s.offset;
    for (std::uint32_t i = 0; i < s.size; ++i) {
      if (inc[i] == e) {
        inc[i] = inc[s.size - 1];
        --s.size;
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
  const EdgeRange inc = incident(v);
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
