#include "qmp/view/roadmap.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/planners/quotientspace/QRRT.h>

#include "qmp/planners/qmp.h"

namespace qmp::view {

namespace ob = ompl::base;
using json = nlohmann::ordered_json;

namespace {

/// One level's graph, with indices local to the level.
struct LevelGraph {
  std::vector<unsigned> vertices;  ///< PlannerData indices
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<std::vector<std::pair<std::size_t, double>>> adjacent;
  std::size_t start{0}, goal{1};
};

/// The shortest path from g.start to g.goal (Dijkstra), empty if none.
std::vector<std::size_t> shortestPath(const LevelGraph& g) {
  const std::size_t n = g.vertices.size();
  if (g.start >= n || g.goal >= n) return {};
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, n);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[g.start] = 0.0;
  queue.push({0.0, g.start});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (const auto& [u, w] : g.adjacent[v]) {
      if (d + w < dist[u]) {
        dist[u] = d + w;
        parent[u] = v;
        queue.push({dist[u], u});
      }
    }
  }
  if (!std::isfinite(dist[g.goal])) return {};
  std::vector<std::size_t> path;
  for (std::size_t v = g.goal; v != g.start; v = parent[v]) path.push_back(v);
  path.push_back(g.start);
  return {path.rbegin(), path.rend()};
}

}  // namespace

bool addRoadmaps(json& result, const ob::Planner& planner, const problem::Problem& problem) {
  if (dynamic_cast<const ompl::geometric::QRRT*>(&planner) != nullptr) return false;
  if (!result.contains("levels") || !result["levels"].is_array() || result["levels"].empty())
    return false;
  json& levels = result["levels"];
  const bool isQmp = dynamic_cast<const planners::QMP*>(&planner) != nullptr;
  ob::PlannerData data(problem.full());
  planner.getPlannerData(data);

  // Level of each vertex: QMP's tag (from 1); one level for other planners.
  const std::size_t count = levels.size();
  std::vector<LevelGraph> graphs(count);
  std::vector<std::size_t> levelOf(data.numVertices(), count), local(data.numVertices(), 0);
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    const int tag = data.getVertex(i).getTag();
    const std::size_t k = isQmp ? static_cast<std::size_t>(tag - 1) : count - 1;
    if (tag < 1 && isQmp) continue;
    if (k >= count) continue;
    levelOf[i] = k;
    local[i] = graphs[k].vertices.size();
    graphs[k].vertices.push_back(i);
  }
  if (!isQmp && data.numStartVertices() > 0 && data.numGoalVertices() > 0) {
    graphs.back().start = local[data.getStartIndex(0)];
    graphs.back().goal = local[data.getGoalIndex(0)];
  }

  const ob::StateSpacePtr& space = problem.full()->getStateSpace();
  std::vector<double> reals;
  std::vector<unsigned> to;
  for (std::size_t k = 0; k < count; ++k) {
    LevelGraph& g = graphs[k];
    g.adjacent.resize(g.vertices.size());
    json vertices = json::array();
    for (std::size_t a = 0; a < g.vertices.size(); ++a) {
      space->copyToReals(reals, data.getVertex(g.vertices[a]).getState());
      vertices.push_back(reals);
      data.getEdges(g.vertices[a], to);
      for (unsigned j : to) {
        if (levelOf[j] != k) continue;
        ob::Cost weight(1.0);
        data.getEdgeWeight(g.vertices[a], j, &weight);
        const std::size_t b = local[j];
        g.edges.emplace_back(a, b);
        g.adjacent[a].emplace_back(b, weight.value());
        g.adjacent[b].emplace_back(a, weight.value());
      }
    }
    json edges = json::array();
    for (const auto& [a, b] : g.edges) edges.push_back({a, b});
    levels[k]["roadmap"] = {
        {"vertices", std::move(vertices)}, {"edges", std::move(edges)}, {"path", shortestPath(g)}};
  }
  return true;
}

}  // namespace qmp::view
