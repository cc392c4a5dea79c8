// QMP* (QMPstar): QMP with PRM*'s connections that keeps improving its
// path until the termination condition; and QMP itself, unchanged by it.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>

#include "qmp/planners/qmp.h"
#include "qmp_test_util.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using qmp::planners::QMP;
using namespace qmp_test;  // NOLINT: the test problems

using QMPStarTest = QuietOmpl;

namespace {

/// What a seeded run of QMP leaves: vertices and edges per level, the
/// raw path's length and its state count.
struct Fingerprint {
  std::vector<std::size_t> vertices, edges;
  double length{0.0};
  std::size_t states{0};
};

Fingerprint runHypercube4(const std::string& mode, unsigned seed) {
  auto levels = hypercube(4);
  QMP planner(levels);
  planner.setSeed(seed);
  EXPECT_TRUE(planner.params().setParam("mode", mode));
  planner.setProblemDefinition(problem(levels.back(), ones(4, 0.0), ones(4, 1.0)));
  planner.setup();
  EXPECT_EQ(solveWithin(planner, kBudget6), ob::PlannerStatus::EXACT_SOLUTION);
  Fingerprint f;
  for (const auto& s : planner.levelStats()) {
    f.vertices.push_back(s.vertices);
    f.edges.push_back(s.edges);
  }
  auto path = planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  f.length = path->length();
  f.states = path->getStateCount();
  return f;
}

}  // namespace

TEST_F(QMPStarTest, QmpWithoutTheStarStrategyPlansAsBeforeInBothModes) {
  // Seeded runs of QMP on the 4-D hypercube as recorded before QMP* was
  // added: its PRM* connections and its search after the first path are
  // all behind the star strategy, so mode=paper and the default keep
  // every vertex, edge and path.
  struct Expected {
    const char* mode;
    unsigned seed;
    std::vector<std::size_t> vertices, edges;
    double length;
    std::size_t states;
  };
  const std::vector<Expected> expected = {
      {"paper", 1, {30, 439, 2881}, {77, 1507, 5381}, 4.0328318967439234, 39},
      {"paper", 2, {12, 51, 142}, {25, 102, 250}, 3.7883175902159891, 11},
      {"paper", 3, {30, 194, 1073}, {73, 522, 2055}, 4.3233505358185624, 24},
      {"default", 1, {30, 9, 10}, {77, 8, 9}, 3.9095430232804986, 9},
      {"default", 2, {12, 6, 7}, {25, 5, 6}, 3.924131353537804, 6},
      {"default", 3, {30, 8, 9}, {73, 7, 8}, 3.8845475870003066, 8}};
  for (const Expected& e : expected) {
    SCOPED_TRACE(std::string(e.mode) + " seed " + std::to_string(e.seed));
    const Fingerprint f = runHypercube4(e.mode, e.seed);
    EXPECT_EQ(f.vertices, e.vertices);
    EXPECT_EQ(f.edges, e.edges);
    EXPECT_NEAR(f.length, e.length, 1e-9);
    EXPECT_EQ(f.states, e.states);
  }
}
