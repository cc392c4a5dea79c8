// QMP on the 2-D built-in problems: 20 of 20 seeds, every path certified;
// and the paper's algorithm (mode=paper) end to end. Each solve stops on a
// count of termination checks, not on the clock.
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "qmp/error.h"
#include "qmp/planners/qmp.h"
#include "qmp/problem/builtin.h"
#include "qmp/problem/planner_factory.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// About ten times the termination checks of the slowest of these runs
/// (nonsimple: 122754; the paper's mode: 40397).
constexpr unsigned kChecks = 1500000;

/// Solves `problem` with QMP (seed, parameters) within kChecks termination
/// checks; the path is certified.
void expectSolves(const qmp::problem::Problem& problem, unsigned seed,
                  const std::map<std::string, std::string>& params = {}) {
  qmp::problem::PlannerOptions options;
  options.seed = seed;
  options.params = params;
  auto planner = qmp::problem::makePlanner("qmp", problem, options);
  auto pdef = std::make_shared<ob::ProblemDefinition>(problem.full());
  pdef->setStartAndGoalStates(problem.startState(), problem.goalState());
  planner->setProblemDefinition(pdef);
  planner->setup();
  ob::IterationTerminationCondition checks(kChecks);
  ASSERT_EQ(planner->solve(checks), ob::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
  const auto cert = problem.certify(*pdef->getSolutionPath()->as<og::PathGeometric>());
  EXPECT_TRUE(cert.valid) << "seed " << seed << ": " << cert.reason;
}

}  // namespace

class QmpOnBuiltins : public ::testing::TestWithParam<std::string> {};

TEST_P(QmpOnBuiltins, SolvesTwentyOfTwentySeedsWithCertifiedPaths) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto problem = qmp::problem::makeBuiltin(GetParam());
  for (unsigned seed = 1; seed <= 20; ++seed) ASSERT_NO_FATAL_FAILURE(expectSolves(problem, seed));
}

INSTANTIATE_TEST_SUITE_P(TwoD, QmpOnBuiltins,
                         ::testing::Values("builtin:planar-arm", "builtin:nonsimple",
                                           "builtin:spurious"),
                         [](const auto& info) {
                           std::string n = info.param.substr(8);
                           for (auto& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(QmpPaperMode, SolvesTheHypercubeAndThePlanarArmWithThePapersSettings) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  for (const std::string name : {"builtin:hypercube-8", "builtin:planar-arm"}) {
    const auto problem = qmp::problem::makeBuiltin(name);
    qmp::problem::PlannerOptions options;
    options.params = {{"mode", "paper"}};
    auto planner = qmp::problem::makePlanner("qmp", problem, options);
    const auto& settings = planner->as<qmp::planners::QMP>()->settings();
    EXPECT_TRUE(settings.isPaper()) << name;
    EXPECT_EQ(settings.restriction.share, 0.0);
    EXPECT_FALSE(settings.liftPath);
    EXPECT_EQ(settings.connect, qmp::planners::ConnectStrategy::Graph);
    EXPECT_EQ(settings.metric, qmp::planners::Metric::Graph);
    EXPECT_EQ(settings.solvedLevelWeight, 1.0);
    EXPECT_EQ(settings.epsilon, problem.epsilon) << "the problem's epsilon";
    for (unsigned seed = 1; seed <= 3; ++seed) {
      ASSERT_NO_FATAL_FAILURE(expectSolves(problem, seed, options.params)) << name;
    }
  }
}

TEST(QmpParameters, AValueOutOfRangeIsAnInputErrorNamingTheParameter) {
  const auto problem = qmp::problem::makeBuiltin("builtin:hypercube-6");
  for (const auto& [key, value] : std::map<std::string, std::string>{
           {"epsilon", "0"}, {"restriction_share", "-1"}, {"side_step_tries", "-5"}}) {
    qmp::problem::PlannerOptions options;
    options.params = {{key, value}};
    try {
      qmp::problem::makePlanner("qmp", problem, options);
      ADD_FAILURE() << key << "=" << value << " was accepted";
    } catch (const qmp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  }
}
