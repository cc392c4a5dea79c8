// Several threads check the same states and motions on one SpaceInformation
// and must give the one-thread answers; OMPL's parallel planners run on the
// problem layer's checkers. The tests are named ThreadSafety.* so that the
// ThreadSanitizer build of .ci/run selects them.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/tools/multiplan/ParallelPlan.h>
#include <ompl/util/Console.h>

#include "qmp/problem/build.h"
#include "qmp/problem/builtin.h"
#include "qmp/problem/planner_factory.h"
#include "qmp/spaces/owned_state.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;
using qmp::spaces::OwnedState;

constexpr int kThreads = 4;
constexpr std::size_t kStates = 300;

/// States drawn uniformly, and motions from each towards the next one.
struct Queries {
  std::vector<OwnedState> from, to;
};

Queries drawQueries(const ob::SpaceInformation& si, double fraction) {
  Queries q;
  const ob::StateSamplerPtr sampler = si.allocStateSampler();
  for (std::size_t i = 0; i < kStates; ++i) {
    q.from.emplace_back(si.getStateSpace());
    sampler->sampleUniform(q.from.back().get());
  }
  for (std::size_t i = 0; i < kStates; ++i) {
    q.to.emplace_back(si.getStateSpace());
    si.getStateSpace()->interpolate(q.from[i].get(), q.from[(i + 1) % kStates].get(), fraction,
                                    q.to.back().get());
  }
  return q;
}

/// Every answer of the checker and the motion validator on `q`.
struct Answers {
  std::vector<int> state, motion, motionLast;
  std::vector<double> lastFraction;
  bool operator==(const Answers& o) const {
    return state == o.state && motion == o.motion && motionLast == o.motionLast &&
           lastFraction == o.lastFraction;
  }
};

/// The answers, computed in the order offset, offset + 1, ... (wrapping
/// round), so that threads query different states at the same time.
Answers answer(const ob::SpaceInformation& si, const Queries& q, std::size_t offset) {
  Answers a;
  a.state.resize(kStates);
  a.motion.resize(kStates);
  a.motionLast.resize(kStates);
  a.lastFraction.resize(kStates);
  OwnedState last(si.getStateSpace());
  const ob::MotionValidator& mv = *si.getMotionValidator();
  for (std::size_t k = 0; k < kStates; ++k) {
    const std::size_t i = (k + offset) % kStates;
    a.state[i] = si.isValid(q.from[i].get());
    a.motion[i] = mv.checkMotion(q.from[i].get(), q.to[i].get());
    std::pair<ob::State*, double> lastValid{last.get(), -1.0};
    a.motionLast[i] = mv.checkMotion(q.from[i].get(), q.to[i].get(), lastValid);
    a.lastFraction[i] = lastValid.second;
  }
  return a;
}

/// Checks that kThreads threads, all at once, give the one-thread answers,
/// and that those answers are not all alike (the queries test something).
void expectThreadsAgree(const ob::SpaceInformationPtr& si, double fraction,
                        const std::string& what) {
  const Queries q = drawQueries(*si, fraction);
  const Answers one = answer(*si, q, 0);
  std::size_t valid = 0, validMotions = 0;
  for (std::size_t i = 0; i < kStates; ++i) {
    valid += one.state[i] != 0 ? 1 : 0;
    validMotions += one.motion[i] != 0 ? 1 : 0;
    EXPECT_EQ(one.motion[i], one.motionLast[i]) << what << ": motion " << i;
  }
  EXPECT_GT(valid, 0u) << what;
  EXPECT_LT(valid, kStates) << what;
  EXPECT_GT(validMotions, 0u) << what;
  EXPECT_LT(validMotions, kStates) << what;

  std::vector<Answers> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] { results[t] = answer(*si, q, t * kStates / kThreads); });
  }
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_TRUE(results[t] == one) << what << ": thread " << t << " disagrees with one thread";
  }
}

std::string doubleL() { return std::string(QMP_SOURCE_DIR) + "/examples/double_l.yaml"; }

qmp::problem::Problem load(const std::string& path) {
  qmp::problem::BuildOptions options;
  options.nestingSamples = 0;
  return qmp::problem::loadProblemFile(path, options);
}

TEST(ThreadSafety, DoubleLLevelsGiveTheOneThreadAnswersOnFourThreads) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qmp::problem::Problem problem = load(doubleL());
  ASSERT_EQ(problem.levels.size(), 2u);  // a sphere in R^3, then the body in SE(3)
  for (std::size_t k = 0; k < problem.levels.size(); ++k) {
    expectThreadsAgree(problem.levels[k].si, 0.1, "level " + std::to_string(k + 1));
  }
  expectThreadsAgree(problem.certificateSi, 0.02, "certificate");
}

TEST(ThreadSafety, UrdfArmLevelsGiveTheOneThreadAnswersOnFourThreads) {
  // The 2R arm of the problem-layer error tests (self-collision), with a
  // post that the upper link alone (level 1) touches near shoulder = pi/2.
  const fs::path dir = fs::temp_directory_path() / "qmp_thread_safety_arm";
  fs::create_directories(dir);
  const std::string data = std::string(QMP_SOURCE_DIR) + "/tests/problem/data/errors/";
  std::ofstream(dir / "arm.yaml")
      << "robot: {urdf: " << data << "arm.urdf}\n"
      << "levels: [{joints: [shoulder]}, full]\n"
      << "world:\n  - {name: post, box: [0.2, 0.2, 1], pose: {xyz: [0, 0.8, 0]}}\n"
      << "start: {joints: {shoulder: 0, elbow: 0}}\n"
      << "goal: {joints: {shoulder: 1, elbow: 0.5}}\n";
  const qmp::problem::Problem problem = load((dir / "arm.yaml").string());
  fs::remove_all(dir);
  ASSERT_EQ(problem.levels.size(), 2u);
  for (std::size_t k = 0; k < problem.levels.size(); ++k) {
    expectThreadsAgree(problem.levels[k].si, 0.3, "arm level " + std::to_string(k + 1));
  }
}

TEST(ThreadSafety, BuiltinPlanarArmGivesTheOneThreadAnswersOnFourThreads) {
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:planar-arm");
  for (std::size_t k = 0; k < problem.levels.size(); ++k) {
    expectThreadsAgree(problem.levels[k].si, 0.3, "planar-arm level " + std::to_string(k + 1));
  }
}

/// A termination condition that stops after `budget` evaluations: an
/// iteration count (the planners evaluate it once per iteration and
/// thread), not a time.
ob::PlannerTerminationCondition afterEvaluations(std::atomic<long>& count, long budget) {
  return ob::PlannerTerminationCondition([&count, budget] { return ++count > budget; });
}

void expectCertified(const qmp::problem::Problem& problem, const ob::ProblemDefinition& pdef) {
  const auto* path = pdef.getSolutionPath()->as<og::PathGeometric>();
  const qmp::problem::Certificate certificate = problem.certify(*path);
  EXPECT_TRUE(certificate.valid) << certificate.reason;
}

TEST(ThreadSafety, ParallelPlanRunsTwoQmpPlannersOnTheDoubleLAndThePathCertifies) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qmp::problem::Problem problem = load(doubleL());
  auto pdef = std::make_shared<ob::ProblemDefinition>(problem.full());
  pdef->setStartAndGoalStates(problem.startState(), problem.goalState());
  ompl::tools::ParallelPlan parallel(pdef);
  for (const std::uint_fast32_t seed : {1u, 2u}) {
    qmp::problem::PlannerOptions options;
    options.seed = seed;
    const ob::PlannerPtr planner = qmp::problem::makePlanner("qmp", problem, options);
    planner->setProblemDefinition(pdef);
    planner->setup();  // here, not on the planning threads
    parallel.addPlanner(planner);
  }
  std::atomic<long> evaluations{0};
  const ob::PlannerStatus status =
      parallel.solve(afterEvaluations(evaluations, 2000000), 1, 1, false);
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << evaluations.load() << " evaluations";
  expectCertified(problem, *pdef);
}

TEST(ThreadSafety, ParallelRrtOnTwoThreadsSolvesADoubleLQueryAndThePathCertifies) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qmp::problem::Problem problem = load(doubleL());
  // The full level's own space; start and goal on one side of the wall,
  // since the hole is too narrow for RRT to find within a test's budget.
  ob::ScopedState<> goal(problem.full()->getStateSpace());
  goal = std::vector<double>{4.0, 2.0, 1.5, 0.0, 0.0, 0.7071067811865476, 0.7071067811865476};
  auto pdef = std::make_shared<ob::ProblemDefinition>(problem.full());
  pdef->setStartAndGoalStates(problem.startState(), goal);
  og::pRRT planner(problem.full());
  planner.setThreadCount(2);
  planner.setProblemDefinition(pdef);
  planner.setup();
  std::atomic<long> evaluations{0};
  const ob::PlannerStatus status = planner.solve(afterEvaluations(evaluations, 400000));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << evaluations.load() << " evaluations";
  expectCertified(problem, *pdef);
}

}  // namespace
