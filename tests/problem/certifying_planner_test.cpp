#include "qmp/problem/certifying_planner.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/RandomNumbers.h>

#include "../ompl_leaks.h"
#include "qmp/problem/builtin.h"
#include "qmp/problem/planner_factory.h"

namespace qp = qmp::problem;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// A motion of a path, by copies of its two end states.
using Motion = std::pair<ob::ScopedState<>, ob::ScopedState<>>;

/// What the test certifier saw: every path it was handed, and the motions it rejected.
struct Seen {
  std::vector<og::PathGeometric> paths;
  std::vector<Motion> rejected;
};

/// The problem's certifier, except that the first `failures` paths fail at
/// their middle segment, as a path that grazes an obstacle at the planning
/// resolution fails the finer certificate.
qp::Certifier failingFirst(const qp::Problem& problem, unsigned failures,
                           const std::shared_ptr<Seen>& seen) {
  return qp::Certifier::stoppable(
      [real = problem.certify, failures, seen](const og::PathGeometric& path,
                                              const qp::Certifier::Stop& stop) {
        seen->paths.push_back(path);
        if (seen->paths.size() > failures) return real(path, stop);
        const std::size_t segment = (path.getStateCount() - 1) / 2;
        const ob::SpaceInformationPtr& si = path.getSpaceInformation();
        seen->rejected.emplace_back(ob::ScopedState<>(si), ob::ScopedState<>(si));
        si->copyState(seen->rejected.back().first.get(), path.getState(segment));
        si->copyState(seen->rejected.back().second.get(), path.getState(segment + 1));
        qp::Certificate c;
        c.resolution = 0.002;
        c.segment = static_cast<int>(segment);
        c.reason = "segment " + std::to_string(segment) + " collides (test)";
        return c;
      });
}

bool contains(const og::PathGeometric& path, const Motion& m) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const ob::State* a = path.getState(i);
    const ob::State* b = path.getState(i + 1);
    if ((si->equalStates(a, m.first.get()) && si->equalStates(b, m.second.get())) ||
        (si->equalStates(b, m.first.get()) && si->equalStates(a, m.second.get())))
      return true;
  }
  return false;
}

struct Outcome {
  ob::PlannerStatus status;
  qp::CertifyRecord record;
  bool exact{false};
};

/// Plans with `name` wrapped in a CertifyingPlanner whose certifier fails
/// the first `failures` paths. The run stops at the certified path; the
/// time limit is only a guard against a planner that never finds one.
/// (OMPL's LazyPRM, which adds its invalid samples too, gets lost in the
/// 4-dimensional corridor; it has the 3-dimensional one.)
Outcome planWith(const std::string& name, unsigned failures, const std::shared_ptr<Seen>& seen,
                 std::uint32_t seed = 7) {
  const qmp::test::OmplLeaksIgnored omplLeaks(name);
  ompl::RNG::setSeed(seed);
  qp::Problem problem =
      qp::makeBuiltin(name == "lazyprm" ? "builtin:hypercube-3" : "builtin:hypercube-4");
  problem.certify = failingFirst(problem, failures, seen);
  qp::PlannerOptions options;
  options.seed = seed;
  options.certifyAndRetry = true;
  const ob::PlannerPtr planner = qp::makePlanner(name, problem, options);
  const auto certifying = std::dynamic_pointer_cast<qp::CertifyingPlanner>(planner);
  EXPECT_TRUE(certifying) << name;
  og::SimpleSetup setup(problem.full());
  setup.setStartAndGoalStates(problem.startState(), problem.goalState());
  setup.setPlanner(planner);
  Outcome out;
  out.status = setup.solve(ob::timedPlannerTerminationCondition(120.0));
  out.exact = setup.haveExactSolutionPath();
  if (certifying) out.record = certifying->record();
  return out;
}

}  // namespace

TEST(CertifyingPlanner, RetriesAPlannerWhoseFirstPathFailsUntilOneIsCertified) {
  for (const std::string name : {"qmp", "prm", "lazyprm", "rrtconnect", "kpiece", "est"}) {
    auto seen = std::make_shared<Seen>();
    const Outcome out = planWith(name, 2, seen);
    EXPECT_EQ(out.status, ob::PlannerStatus::EXACT_SOLUTION) << name;
    EXPECT_TRUE(out.exact) << name;
    EXPECT_TRUE(out.record.certified) << name;
    EXPECT_EQ(out.record.paths, 3u) << name;
    EXPECT_EQ(out.record.retries, 2u) << name;
    EXPECT_EQ(seen->paths.size(), 3u) << name;
    EXPECT_TRUE(out.record.last.valid) << name;
  }
}

// A planner that can drop a motion (QMP, PRM, LazyPRM) keeps its roadmap
// and never returns a rejected motion again, nor is it restarted.
TEST(CertifyingPlanner, ARoadmapPlannerDropsTheFailedMotionAndKeepsTheRest) {
  for (const std::string name : {"qmp", "prm", "lazyprm"}) {
    auto seen = std::make_shared<Seen>();
    const Outcome out = planWith(name, 3, seen);
    ASSERT_TRUE(out.record.certified) << name;
    EXPECT_EQ(out.record.restarts, 0u) << name;
    ASSERT_EQ(seen->rejected.size(), 3u) << name;
    for (std::size_t i = 0; i < seen->rejected.size(); ++i)
      for (std::size_t j = i + 1; j < seen->paths.size(); ++j)
        EXPECT_FALSE(contains(seen->paths[j], seen->rejected[i]))
            << name << ": path " << j << " has the motion rejected in path " << i;
  }
}

// QRRT holds its solution and returns it again: it cannot drop a motion, so
// once the rejected path comes back it is cleared and plans afresh.
TEST(CertifyingPlanner, RestartsAPlannerThatReturnsARejectedMotionAgain) {
  auto seen = std::make_shared<Seen>();
  const Outcome out = planWith("qrrt", 2, seen);
  ASSERT_TRUE(out.record.certified);
  EXPECT_EQ(out.record.retries, 2u);
  EXPECT_GE(out.record.restarts, 1u);
}

TEST(CertifyingPlanner, EndsWithNoPathWhenTheTimeLimitStopsCertification) {
  ompl::RNG::setSeed(3);
  qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  auto calls = std::make_shared<unsigned>(0);
  // The certifier finds the stop condition true, as at the time limit.
  problem.certify = qp::Certifier::stoppable(
      [calls](const og::PathGeometric&, const qp::Certifier::Stop&) {
        ++*calls;
        qp::Certificate c;
        c.stopped = true;
        c.reason = "stopped by the time limit after 0 of 3 segments";
        return c;
      });
  qp::PlannerOptions options;
  options.certifyAndRetry = true;
  const ob::PlannerPtr planner = qp::makePlanner("rrtconnect", problem, options);
  og::SimpleSetup setup(problem.full());
  setup.setStartAndGoalStates(problem.startState(), problem.goalState());
  setup.setPlanner(planner);
  EXPECT_EQ(setup.solve(ob::timedPlannerTerminationCondition(120.0)), ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(setup.haveExactSolutionPath());
  EXPECT_EQ(*calls, 1u);
  const auto& record = std::dynamic_pointer_cast<qp::CertifyingPlanner>(planner)->record();
  EXPECT_FALSE(record.certified);
  EXPECT_EQ(record.paths, 1u);
  EXPECT_EQ(record.retries, 0u);
}

TEST(CertifyingPlanner, IsTheInnerPlannerToOmpl) {
  const qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  qp::PlannerOptions options;
  options.certifyAndRetry = true;
  for (const std::string name : {"qmp", "prm", "kpiece", "qrrt"}) {
    const ob::PlannerPtr wrapped = qp::makePlanner(name, problem, options);
    const ob::PlannerPtr bare = qp::makePlanner(name, problem);
    ASSERT_TRUE(std::dynamic_pointer_cast<qp::CertifyingPlanner>(wrapped)) << name;
    EXPECT_FALSE(std::dynamic_pointer_cast<qp::CertifyingPlanner>(bare)) << name;
    EXPECT_EQ(wrapped->getName(), bare->getName());
    std::map<std::string, std::string> a, b;
    wrapped->params().getParams(a);
    bare->params().getParams(b);
    EXPECT_EQ(a, b) << name;
    EXPECT_EQ(wrapped->getPlannerProgressProperties().size(),
              bare->getPlannerProgressProperties().size())
        << name;
  }
}

TEST(CertifyingPlanner, IsNotUsedForAProblemWithoutACertifier) {
  qp::Problem problem = qp::makeBuiltin("builtin:hypercube-4");
  problem.certify = nullptr;
  qp::PlannerOptions options;
  options.certifyAndRetry = true;
  EXPECT_FALSE(std::dynamic_pointer_cast<qp::CertifyingPlanner>(
      qp::makePlanner("prm", problem, options)));
}
