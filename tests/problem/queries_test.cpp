// problem::planQueries and problem::planRace: several queries on one
// planner, and one query raced on copies of a problem.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "../ompl_leaks.h"
#include "plan_test_util.h"
#include "qmp/error.h"
#include "qmp/problem/load.h"
#include "qmp/problem/planner_factory.h"
#include "qmp/problem/queries.h"
#include "qmp/problem/race.h"

namespace qp = qmp::problem;

namespace {

using qmp::test::expectNear;
using qmp::test::kDoubleL;

/// The file's query, its reverse, and a pair of states from the first path.
std::vector<qp::Query> threeQueries(const qp::Problem& problem, const qp::PlanResult& first) {
  const std::vector<double>& mid = first.path[first.path.size() / 2];
  return {{"file", problem.start, problem.goal},
          {"reversed", problem.goal, problem.start},
          {"middle", mid, problem.start}};
}

}  // namespace

TEST(Queries, EachQueryOnOnePlannerIsCertifiedAndRunsFromItsStartToItsGoal) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qp::Problem problem = qp::load(kDoubleL);
  qp::PlanRequest request;
  request.seed = 5;
  request.timeLimit = 120.0;
  const qp::PlanResult first = qp::plan(problem, request);
  ASSERT_TRUE(first.solved()) << first.reason;
  const std::vector<qp::Query> queries = threeQueries(problem, first);

  const std::vector<qp::PlanResult> results = qp::planQueries(problem, queries, request);
  ASSERT_EQ(results.size(), queries.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    SCOPED_TRACE(queries[i].name);
    ASSERT_TRUE(results[i].solved()) << results[i].status << ": " << results[i].reason;
    EXPECT_TRUE(results[i].certified);
    expectNear(results[i].path.front(), queries[i].start);
    expectNear(results[i].path.back(), queries[i].goal);
  }
  // One planner: its roadmap only grows from query to query.
  EXPECT_EQ(results[0].plannerObject, results[2].plannerObject);
  EXPECT_GE(results[2].levels[0].vertices, results[0].levels[0].vertices);
  // The first query on a new planner is plan() itself.
  EXPECT_EQ(results[0].path, first.path);

  const std::vector<qp::PlanResult> again = qp::planQueries(problem, queries, request);
  for (std::size_t i = 0; i < results.size(); ++i) EXPECT_EQ(again[i].path, results[i].path);
}

TEST(Queries, AFreshPlannerPerQueryRepeatsPlan) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qp::Problem problem = qp::load(kDoubleL);
  qp::PlanRequest request;
  request.seed = 5;
  request.timeLimit = 120.0;
  qp::Problem reversed = problem;
  std::swap(reversed.start, reversed.goal);
  const qp::PlanResult alone = qp::plan(reversed, request);
  qp::QueriesOptions fresh;
  fresh.reusePlanner = false;
  const std::vector<qp::PlanResult> results = qp::planQueries(
      problem, {{"a", problem.start, problem.goal}, {"b", problem.goal, problem.start}}, request,
      fresh);
  ASSERT_TRUE(results[1].solved()) << results[1].reason;
  EXPECT_NE(results[0].plannerObject, results[1].plannerObject);
  EXPECT_EQ(results[1].path, alone.path);
}

TEST(Queries, AStartInCollisionIsThatQuerysStatusAndTheNextOneRuns) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qp::Problem problem = qp::load(kDoubleL);
  std::vector<double> inWall = problem.start;
  inWall[0] = -0.1;  // the wall's plane, away from its hole
  inWall[1] = -5.0;
  std::vector<double> outside = problem.start;
  outside[2] = 1e6;
  qp::PlanRequest request;
  request.seed = 2;
  request.timeLimit = 120.0;
  const std::vector<qp::PlanResult> results =
      qp::planQueries(problem,
                      {{"wall", inWall, problem.goal},
                       {"outside", problem.start, outside},
                       {"file", problem.start, problem.goal}},
                      request);
  EXPECT_EQ(results[0].status, "invalid start");
  EXPECT_EQ(results[1].status, "invalid goal");
  EXPECT_TRUE(results[2].solved()) << results[2].reason;
}

TEST(Queries, AFileOfTheWrongSizeOrWithoutNumbersIsBadInputNamingTheField) {
  const qp::Problem problem = qp::load(kDoubleL);
  const auto message = [&](const std::string& text) {
    try {
      qp::parseQueries(text, "q.yaml", problem);
    } catch (const qmp::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("- {start: [1, 2, 3], goal: [0, 0, 0, 0, 0, 0, 1]}")
                .find("q.yaml: queries[0]: "
                      "field 'start' has 3"),
            std::string::npos);
  EXPECT_NE(message("- {start: [3, 0, 0, 0, 0, 0, 1], goal: [a, 0, 0, 0, 0, 0, 1]}")
                .find("field 'goal[0]' is not a number"),
            std::string::npos);
  EXPECT_NE(message("- {start: [3, 0, 0, 0, 0, 0, 1]}").find("field 'goal' is missing"),
            std::string::npos);
  EXPECT_NE(message("- {start: [3, 0, 0, 0, 0, 0, 1], goal: [3, 0, 0, 0, 0, 0, 1], x: 1}")
                .find("unknown field 'x'"),
            std::string::npos);
  EXPECT_NE(message("[]").find("non-empty list"), std::string::npos);
  EXPECT_NE(message("{other: 1}").find("field 'queries' is missing"), std::string::npos);
  const std::vector<qp::Query> named = qp::parseQueries(
      "queries:\n  - {name: there, start: [3, 0, 0, 0, 0, 0, 1], goal: [3, 1, 0, 0, 0, 0, 1]}\n"
      "  - {start: [3, 1, 0, 0, 0, 0, 1], goal: [3, 0, 0, 0, 0, 0, 1]}\n",
      "q.yaml", problem);
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(named[0].name, "there");
  EXPECT_EQ(named[1].name, "query 2");
  EXPECT_EQ(named[1].goal, problem.start);
  EXPECT_THROW(qp::readQueries("/nonexistent/q.yaml", problem), qmp::InputError);
}

TEST(Race, TwoRacersOnCopiesSolveAndReportTheWinnersSeed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const qp::Problem problem = qp::load(kDoubleL);
  qp::PlanRequest request;
  request.seed = 11;
  request.timeLimit = 120.0;
  request.threads = 2;
  EXPECT_THROW(qp::plan(problem, request), qmp::InputError);
  EXPECT_THROW(qp::planRace(problem, nullptr, request), qmp::InputError);
  const qp::PlanResult out = qp::planRace(
      problem, [] { return qp::load(kDoubleL); }, request);
  ASSERT_TRUE(out.solved()) << out.status << ": " << out.reason;
  EXPECT_EQ(out.threads, 2u);
  ASSERT_LT(out.winner, 2u);
  EXPECT_EQ(out.seed, 11u + out.winner);
  expectNear(out.path.front(), problem.start);
  expectNear(out.path.back(), problem.goal);
  // The winner alone, with its seed, plans the same path.
  qp::PlanRequest alone = request;
  alone.threads = 1;
  alone.seed = out.seed;
  EXPECT_EQ(qp::plan(problem, alone).path, out.path);
}

TEST(Queries, EveryPlannerRunsTwoQueriesOnePlannerOrNot) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const qp::Problem problem = qp::load("builtin:hypercube-4");
  qp::PlanRequest request;
  request.seed = 1;
  request.timeLimit = 1.0;  // whether a planner solves in time is not what is checked
  const std::vector<qp::Query> queries = {{"there", problem.start, problem.goal},
                                          {"back", problem.goal, problem.start}};
  for (const std::string& name : qp::plannerNames()) {
    SCOPED_TRACE(name);
    request.planner = name;
    const qmp::test::OmplLeaksIgnored omplLeaks(name);
    const std::vector<qp::PlanResult> results = qp::planQueries(problem, queries, request);
    ASSERT_EQ(results.size(), 2u);
    const bool kept = results[0].plannerObject == results[1].plannerObject;
    EXPECT_EQ(kept, name == "qmp" || name == "prm" || name == "lazyprm" || name == "qmpstar" ||
                        name == "prmstar");
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_NE(results[i].status, "error") << results[i].reason;
      if (!results[i].solved()) continue;
      expectNear(results[i].path.front(), queries[i].start);
      expectNear(results[i].path.back(), queries[i].goal);
    }
  }
}
