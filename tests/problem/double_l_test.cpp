// The default example end to end: QMP on automatic levels, the path
// certified at 2 mm, within a count of termination checks.
#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "qmp/planners/qmp.h"
#include "qmp/problem/build.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

TEST(DoubleL, QmpSolvesTheDefaultExampleWithAFixedSeedAndTheCertificateHolds) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto problem =
      qmp::problem::loadProblemFile(std::string(QMP_SOURCE_DIR) + "/examples/double_l.yaml");
  qmp::planners::QMP planner(problem.levelSpaces());
  planner.setSeed(1);
  qmp::planners::QMPSettings settings = planner.settings();
  settings.epsilon = problem.epsilon;
  planner.setSettings(settings);
  planner.setPathCertifier(
      [&](const og::PathGeometric& path) { return problem.certify(path).segment; });
  auto pdef = std::make_shared<ob::ProblemDefinition>(problem.full());
  pdef->setStartAndGoalStates(problem.startState(), problem.goalState());
  planner.setProblemDefinition(pdef);
  planner.setup();
  ob::IterationTerminationCondition checks(200000);  // the run takes 10226
  const auto status = planner.solve(checks);
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << planner.failureReason();
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  const auto certificate = problem.certify(*path);
  EXPECT_TRUE(certificate.valid) << certificate.reason;
  EXPECT_NEAR(certificate.resolution, 0.002, 1e-12);
  for (const auto& s : planner.levelStats()) {
    std::cout << "level: " << s.vertices << " vertices, " << s.edges << " edges, " << s.samples
              << " samples\n";
  }
}
