#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "qmp/planners/graph_search.h"
#include "qmp/planners/roadmap.h"
#include "qmp/spaces/owned_state.h"

namespace ob = ompl::base;
using qmp::planners::GraphPoint;
using qmp::planners::GraphSearch;
using qmp::planners::kNone;
using qmp::planners::Roadmap;
using qmp::planners::VertexId;

namespace {

std::shared_ptr<ob::RealVectorStateSpace> plane() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(-10, 10);
  return space;
}

VertexId add(Roadmap& g, double x, double y) {
  qmp::spaces::OwnedState s(g.space());
  s.as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
  s.as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
  return g.addVertex(s.get());
}

void link(Roadmap& g, VertexId a, VertexId b) {
  g.addEdge(a, b, g.space()->distance(g.state(a), g.state(b)));
}

}  // namespace

TEST(Roadmap, EdgesStoreTheirLengthAndTotalLengthIsTheirSum) {
  Roadmap g(plane());
  const auto a = add(g, 0, 0), b = add(g, 3, 4), c = add(g, 3, 0);
  link(g, a, b);
  link(g, b, c);
  EXPECT_DOUBLE_EQ(g.edge(0).length, 5.0);
  EXPECT_DOUBLE_EQ(g.totalLength(), 9.0);
  EXPECT_EQ(g.edgeCount(), 2u);
}

TEST(Roadmap, UnionFindTracksComponentsAndEdgeRemoval) {
  Roadmap g(plane());
  const auto a = add(g, 0, 0), b = add(g, 1, 0), c = add(g, 2, 0), d = add(g, 5, 5);
  link(g, a, b);
  link(g, b, c);
  EXPECT_TRUE(g.sameComponent(a, c));
  EXPECT_FALSE(g.sameComponent(a, d));
  g.removeEdge(1);
  EXPECT_FALSE(g.sameComponent(a, c));
  EXPECT_TRUE(g.sameComponent(a, b));
  EXPECT_DOUBLE_EQ(g.totalLength(), 1.0);
}

// The incident lists share one pool: lists that grow in turn move within it
// and keep their edges in insertion order; a removal swaps in the last one.
TEST(Roadmap, IncidentListsKeepTheirEdgesWhileTheyGrowInTurn) {
  Roadmap g(plane());
  std::vector<VertexId> v;
  for (int i = 0; i < 6; ++i) v.push_back(add(g, i, 0));
  std::vector<std::vector<qmp::planners::EdgeId>> expected(v.size());
  for (int round = 0; round < 9; ++round) {
    for (std::size_t i = 1; i < v.size(); ++i) {
      const auto e = g.addEdge(v[0], v[i], 1.0 + round);
      expected[0].push_back(e);
      expected[i].push_back(e);
    }
  }
  const auto self = g.addEdge(v[2], v[2], 0.0);  // a loop is listed once
  expected[2].push_back(self);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto inc = g.incident(v[i]);
    EXPECT_EQ(std::vector<qmp::planners::EdgeId>(inc.begin(), inc.end()), expected[i]) << i;
  }
  g.removeEdge(expected[3][1]);
  auto& list = expected[3];
  list[1] = list.back();
  list.pop_back();
  const auto inc = g.incident(v[3]);
  EXPECT_EQ(std::vector<qmp::planners::EdgeId>(inc.begin(), inc.end()), list);
  EXPECT_EQ(g.incident(v[0]).size(), 44u);
  EXPECT_EQ(g.edgeCount(), 45u);
}

// States are copies the roadmap owns: in blocks for R^n (across block
// boundaries, after a reserve too), one by one for other spaces.
TEST(Roadmap, VerticesOwnCopiesOfTheirStatesInEverySpace) {
  Roadmap g(plane());
  g.reserveMore(3, 3);
  for (int i = 0; i < 100; ++i) add(g, i, -i);
  for (VertexId i = 0; i < 100; ++i) {
    const double* x = g.state(i)->as<ob::RealVectorStateSpace::StateType>()->values;
    EXPECT_EQ(x[0], i);
    EXPECT_EQ(x[1], -static_cast<double>(i));
  }
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  se2->setBounds(plane()->getBounds());
  Roadmap h(se2);
  qmp::spaces::OwnedState s(se2);
  for (int i = 0; i < 40; ++i) {
    s.as<ob::SE2StateSpace::StateType>()->setXY(i, 1.0);
    s.as<ob::SE2StateSpace::StateType>()->setYaw(0.01 * i);
    h.addVertex(s.get());
  }
  s.as<ob::SE2StateSpace::StateType>()->setX(-1.0);  // the roadmap's copies do not follow
  for (VertexId i = 0; i < 40; ++i) {
    const auto* x = h.state(i)->as<ob::SE2StateSpace::StateType>();
    EXPECT_EQ(x->getX(), i);
    EXPECT_DOUBLE_EQ(x->getYaw(), 0.01 * i);
  }
}

// RVE: a uniform vertex, then a uniform incident edge, then a uniform
// point on it. On a star with centre c and leaves l1..l3 plus an isolated
// vertex, the centre is drawn 1/5 of the time, and each edge is then
// chosen with probability (1/5)(1/3) from the centre plus 1/5 from its leaf.
TEST(Roadmap, RandomVertexEdgeSamplingFollowsTheVertexThenEdgeDistribution) {
  Roadmap g(plane());
  const auto c = add(g, 0, 0);
  std::vector<VertexId> leaves = {add(g, 1, 0), add(g, 0, 1), add(g, -1, 0)};
  const auto isolated = add(g, 5, 5);
  for (auto l : leaves) link(g, c, l);
  ompl::RNG rng(7);
  const int n = 60000;
  std::map<std::uint32_t, int> edgeHits;
  int isolatedHits = 0;
  double tSum = 0.0;
  for (int i = 0; i < n; ++i) {
    const GraphPoint p = g.sampleRVE(rng);
    if (p.isVertex()) {
      EXPECT_EQ(p.vertex, isolated);
      ++isolatedHits;
      continue;
    }
    ++edgeHits[p.edge];
    EXPECT_GE(p.t, 0.0);
    EXPECT_LE(p.t, 1.0);
    tSum += p.t;
  }
  EXPECT_NEAR(isolatedHits / double(n), 0.2, 0.01);
  for (std::uint32_t e = 0; e < 3; ++e) {
    EXPECT_NEAR(edgeHits[e] / double(n), 0.2 / 3 + 0.2, 0.01) << "edge " << e;
  }
  EXPECT_NEAR(tSum / (n - isolatedHits), 0.5, 0.01);
}

// d_G between points on vertices or edges equals a brute-force reference:
// Floyd-Warshall on the vertices plus the offsets along the two edges.
TEST(GraphSearch, GraphDistanceBetweenEdgePointsEqualsAFloydWarshallReference) {
  Roadmap g(plane());
  ompl::RNG rng(3);
  const int nv = 40;
  for (int i = 0; i < nv; ++i) add(g, rng.uniformReal(-5, 5), rng.uniformReal(-5, 5));
  for (int i = 0; i < 70; ++i) {
    const auto a = VertexId(rng.uniformInt(0, nv - 1)), b = VertexId(rng.uniformInt(0, nv - 1));
    if (a != b) link(g, a, b);
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> D(nv, std::vector<double>(nv, inf));
  for (int i = 0; i < nv; ++i) D[i][i] = 0;
  for (std::uint32_t e = 0; e < g.edgeCount(); ++e) {
    const auto& ed = g.edge(e);
    D[ed.a][ed.b] = std::min(D[ed.a][ed.b], ed.length);
    D[ed.b][ed.a] = D[ed.a][ed.b];
  }
  for (int k = 0; k < nv; ++k)
    for (int i = 0; i < nv; ++i)
      for (int j = 0; j < nv; ++j) D[i][j] = std::min(D[i][j], D[i][k] + D[k][j]);

  auto reference = [&](const GraphPoint& p, const GraphPoint& q) {
    auto ends = [&](const GraphPoint& x) {
      std::vector<std::pair<VertexId, double>> r;
      if (x.isVertex()) {
        r.emplace_back(x.vertex, 0.0);
      } else {
        r.emplace_back(g.edge(x.edge).a, g.offsetToA(x));
        r.emplace_back(g.edge(x.edge).b, g.offsetToB(x));
      }
      return r;
    };
    double best = inf;
    if (!p.isVertex() && !q.isVertex() && p.edge == q.edge) {
      best = std::abs(p.t - q.t) * g.edge(p.edge).length;
    }
    for (auto [u, du] : ends(p))
      for (auto [v, dv] : ends(q)) best = std::min(best, du + D[u][v] + dv);
    return best;
  };
  auto randomPoint = [&]() {
    if (rng.uniform01() < 0.3) return GraphPoint::atVertex(VertexId(rng.uniformInt(0, nv - 1)));
    return GraphPoint::onEdge(std::uint32_t(rng.uniformInt(0, int(g.edgeCount()) - 1)),
                              rng.uniform01());
  };
  GraphSearch search;
  int finite = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const GraphPoint source = randomPoint();
    std::vector<GraphPoint> targets;
    for (int i = 0; i < 5; ++i) targets.push_back(randomPoint());
    search.run(g, source, targets);
    for (const auto& t : targets) {
      const double expected = reference(source, t);
      if (expected == inf) {
        EXPECT_EQ(search.distance(t), inf);
      } else {
        ++finite;
        EXPECT_NEAR(search.distance(t), expected, 1e-9);
      }
    }
  }
  EXPECT_GT(finite, 500);
}

TEST(GraphSearch, RouteListsTheVerticesCrossedInOrder) {
  Roadmap g(plane());
  const auto a = add(g, 0, 0), b = add(g, 1, 0), c = add(g, 2, 0), d = add(g, 3, 0);
  link(g, a, b);
  link(g, b, c);
  link(g, c, d);
  GraphSearch search;
  const GraphPoint source = GraphPoint::onEdge(0, 0.5);   // (0.5, 0)
  const GraphPoint target = GraphPoint::onEdge(2, 0.25);  // (2.25, 0)
  search.run(g, source, {target});
  EXPECT_NEAR(search.distance(target), 1.75, 1e-12);
  std::vector<VertexId> route;
  search.route(target, route);
  EXPECT_EQ(route, (std::vector<VertexId>{b, c}));
  search.run(g, GraphPoint::atVertex(a), {GraphPoint::atVertex(d)});
  search.route(GraphPoint::atVertex(d), route);
  EXPECT_EQ(route, (std::vector<VertexId>{b, c}));
}
