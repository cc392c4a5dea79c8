#include "rejecting_prm.h"

#include <mutex>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/lookup_edge.hpp>

namespace qmp::problem::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// The vertices of `g` whose state equals `state` (a path's states are
/// copies of the roadmap's). A linear scan: it runs once per rejected path.
template <class Graph, class StateMap>
std::vector<typename boost::graph_traits<Graph>::vertex_descriptor> verticesAt(
    const Graph& g, const StateMap& states, const ob::SpaceInformation& si,
    const ob::State* state) {
  std::vector<typename boost::graph_traits<Graph>::vertex_descriptor> found;
  typename boost::graph_traits<Graph>::vertex_iterator v, end;
  for (boost::tie(v, end) = boost::vertices(g); v != end; ++v)
    if (si.equalStates(states[*v], state)) found.push_back(*v);
  return found;
}

bool validSegment(const og::PathGeometric& path, std::size_t segment) {
  return segment + 1 < path.getStateCount();
}

}  // namespace

bool RejectingPRM::rejectSolutionSegment(const og::PathGeometric& path, std::size_t segment) {
  if (!validSegment(path, segment)) return false;
  std::lock_guard<std::mutex> lock(graphMutex_);
  const auto as = verticesAt(g_, stateProperty_, *si_, path.getState(segment));
  const auto bs = verticesAt(g_, stateProperty_, *si_, path.getState(segment + 1));
  bool removed = false;
  for (const Vertex a : as)
    for (const Vertex b : bs)
      if (boost::edge(a, b, g_).second) {
        boost::remove_edge(a, b, g_);  // every parallel edge too
        removed = true;
      }
  if (!removed) return false;
  // The components again, from scratch: the union-find only ever merges.
  Graph::vertex_iterator v, vend;
  for (boost::tie(v, vend) = boost::vertices(g_); v != vend; ++v) disjointSets_.make_set(*v);
  Graph::edge_iterator e, eend;
  for (boost::tie(e, eend) = boost::edges(g_); e != eend; ++e)
    disjointSets_.union_set(boost::source(*e, g_), boost::target(*e, g_));
  return true;
}

bool RejectingLazyPRM::rejectSolutionSegment(const og::PathGeometric& path, std::size_t segment) {
  if (!validSegment(path, segment)) return false;
  const auto as = verticesAt(g_, stateProperty_, *si_, path.getState(segment));
  const auto bs = verticesAt(g_, stateProperty_, *si_, path.getState(segment + 1));
  for (const Vertex a : as)
    for (const Vertex b : bs) {
      if (!boost::lookup_edge(a, b, g_).second) continue;
      boost::remove_edge(a, b, g_);
      const unsigned long component = componentCount_++;
      componentSize_[component] = 0;
      markComponent(a, component);
      return true;
    }
  return false;
}

}  // namespace qmp::problem::detail
