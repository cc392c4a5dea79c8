// QMP on the 2-D built-in problems: 20 of 20 seeds, every path certified.
#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "qmp/problem/builtin.h"
#include "qmp/problem/planner_factory.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

class QmpOnBuiltins : public ::testing::TestWithParam<std::string> {};

TEST_P(QmpOnBuiltins, SolvesTwentyOfTwentySeedsWithCertifiedPaths) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto problem = qmp::problem::makeBuiltin(GetParam());
  for (unsigned seed = 1; seed <= 20; ++seed) {
    qmp::problem::PlannerOptions options;
    options.seed = seed;
    auto planner = qmp::problem::makePlanner("qmp", problem, options);
    auto pdef = std::make_shared<ob::ProblemDefinition>(problem.full());
    pdef->setStartAndGoalStates(problem.startState(), problem.goalState());
    planner->setProblemDefinition(pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
    const auto cert = problem.certify(*pdef->getSolutionPath()->as<og::PathGeometric>());
    EXPECT_TRUE(cert.valid) << "seed " << seed << ": " << cert.reason;
  }
}

INSTANTIATE_TEST_SUITE_P(TwoD, QmpOnBuiltins,
                         ::testing::Values("builtin:planar-arm", "builtin:nonsimple",
                                           "builtin:spurious"),
                         [](const auto& info) {
                           std::string n = info.param.substr(8);
                           for (auto& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });
