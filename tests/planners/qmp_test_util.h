// Small problems for the QMP tests, built from OMPL spaces and lambdas
// (the planner layer sees nothing else), and helpers that solve them within
// a count of termination checks.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "qmp/planners/qmp.h"

namespace qmp_test {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using qmp::planners::QMP;

inline double coord(const ob::State* s, unsigned i) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values[i];
}

/// The hypercube corridor of OMPL's multilevel demos on the first n coords.
inline bool hypercubeValid(const ob::State* s, unsigned n, double w = 0.1) {
  int k = -1;
  for (unsigned i = 0; i < n; ++i)
    if (coord(s, i) > w) k = int(i);
  for (int i = 0; i < k; ++i)
    if (coord(s, unsigned(i)) < 1.0 - w) return false;
  return true;
}

inline ob::SpaceInformationPtr realLevel(unsigned n, std::function<bool(const ob::State*)> valid,
                                         double lo = 0.0, double hi = 1.0,
                                         double resolution = 0.005) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  space->setBounds(lo, hi);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [si = si.get(), valid](const ob::State* s) { return si->satisfiesBounds(s) && valid(s); });
  si->setStateValidityCheckingResolution(resolution);
  si->setup();
  return si;
}

inline std::vector<ob::SpaceInformationPtr> hypercube(unsigned N) {
  std::vector<ob::SpaceInformationPtr> levels;
  for (unsigned n = 2; n <= N; ++n) {
    levels.push_back(realLevel(n, [n](const ob::State* s) { return hypercubeValid(s, n); }));
  }
  return levels;
}

/// A 2-D maze: three walls of thickness 0.02 with alternating gaps.
inline bool mazeValid(const ob::State* s) {
  const double x = coord(s, 0), y = coord(s, 1);
  for (int i = 1; i <= 3; ++i) {
    const double wx = 0.25 * i;
    const bool gapLow = (i % 2) == 1;
    if (std::abs(x - wx) < 0.01) {
      if (gapLow ? y > 0.1 : y < 0.9) return false;
    }
  }
  return true;
}

inline ob::ProblemDefinitionPtr problem(const ob::SpaceInformationPtr& si,
                                        std::vector<double> start, std::vector<double> goal) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
  s = start;
  g = goal;
  pdef->setStartAndGoalStates(s, g);
  return pdef;
}

/// Every state valid and every segment valid under the full robot's motion
/// validator at a 1 mm re-check.
inline void expectValidPath(const og::PathGeometric& path, const ob::SpaceInformationPtr& si,
                            const std::function<bool(const ob::State*)>& valid) {
  ASSERT_GE(path.getStateCount(), 2u);
  auto s = si->allocState();
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const double d = si->distance(path.getState(i), path.getState(i + 1));
    const int steps = std::max(1, int(std::ceil(d / 0.001)));
    for (int j = 0; j <= steps; ++j) {
      si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(j) / steps,
                                       s);
      ASSERT_TRUE(valid(s)) << "segment " << i << " step " << j;
    }
  }
  si->freeState(s);
}

/// The first segment that fails a 1 mm re-check, or -1.
inline int firstInvalidSegment(const og::PathGeometric& path, const ob::SpaceInformationPtr& si,
                               const std::function<bool(const ob::State*)>& valid) {
  ob::ScopedState<> s(si->getStateSpace());
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const double d = si->distance(path.getState(i), path.getState(i + 1));
    const int steps = std::max(1, int(std::ceil(d / 0.001)));
    for (int j = 0; j <= steps; ++j) {
      si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(j) / steps,
                                       s.get());
      if (!valid(s.get())) return int(i);
    }
  }
  return -1;
}

/// Discrete motion checks can clip an obstacle's corner by less than
/// their step; the certifier makes QMP return only paths that pass the
/// 1 mm re-check, as problem/ does with its certifier.
inline void certifyWith(QMP& planner, const ob::SpaceInformationPtr& si,
                        std::function<bool(const ob::State*)> valid) {
  planner.setPathCertifier(
      [si, valid](const og::PathGeometric& path) { return firstInvalidSegment(path, si, valid); });
}

inline std::vector<double> ones(unsigned n, double v) { return std::vector<double>(n, v); }

// Termination checks per solve, about ten times what the slowest run of
// these seeds took (6-D: 197468 with the restriction alone; 8-D: 169;
// 10-D: 509; the maze: 1415 for OMPL's PRM).
inline constexpr unsigned kBudget6 = 2000000;
inline constexpr unsigned kBudget8 = 20000;
inline constexpr unsigned kBudget10 = 20000;
inline constexpr unsigned kBudgetMaze = 20000;

/// Solves with a budget of `checks` evaluations of the termination
/// condition (the planner checks it once per growth and once per
/// connection), so that a run does not depend on the clock.
inline ob::PlannerStatus solveWithin(ob::Planner& planner, unsigned checks) {
  ob::IterationTerminationCondition budget(checks);
  return planner.solve(budget);
}

/// Certifies at 1 mm, solves the n-D hypercube from all 0 to all 1 within
/// `checks` termination checks and checks the path; `what` names the case.
inline void expectSolvesHypercube(QMP& planner, const std::vector<ob::SpaceInformationPtr>& levels,
                                  unsigned n, unsigned checks, const std::string& what) {
  const auto valid = [n](const ob::State* s) { return hypercubeValid(s, n); };
  certifyWith(planner, levels.back(), valid);
  planner.setProblemDefinition(problem(levels.back(), ones(n, 0.0), ones(n, 1.0)));
  planner.setup();
  ASSERT_EQ(solveWithin(planner, checks), ob::PlannerStatus::EXACT_SOLUTION)
      << what << ": " << planner.failureReason();
  auto path = planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  expectValidPath(*path, levels.back(), valid);
}

class QuietOmpl : public ::testing::Test {
 protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

}  // namespace qmp_test
