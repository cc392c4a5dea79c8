#include "qmp/bench/benchmark.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "qmp/error.h"
#include "qmp/problem/builtin.h"

namespace fs = std::filesystem;
namespace qb = qmp::bench;

namespace {

// Seeds OMPL before any test builds an RNG, as the CLI does right after
// parsing its arguments; runBenchmark then finds the seed already set.
constexpr unsigned kSeed = 1;
const bool kSeeded = [] {
  ompl::RNG::setSeed(kSeed);
  return true;
}();

/// A fresh directory per test, removed afterwards.
class BenchmarkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("qmp_bench_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static std::string read(const std::string& file) {
    std::ifstream in(file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

qb::BenchOptions twoPlanners(unsigned runs, double timeLimit) {
  qb::BenchOptions options;
  options.planners = {"prm", "rrtconnect"};
  options.runs = runs;
  options.timeLimit = timeLimit;
  options.seed = kSeed;
  options.quiet = true;
  return options;
}

}  // namespace

TEST_F(BenchmarkTest, WritesOmplsLogAndAJsonSummaryWithEveryRun) {
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-4");
  qb::BenchOptions options = twoPlanners(2, 2.0);
  options.logPath = path("bench.log");
  options.jsonPath = path("bench.json");
  const qb::BenchResult result = qb::runBenchmark(problem, options);

  const std::string log = read(options.logPath);
  EXPECT_EQ(log.rfind("OMPL version", 0), 0u) << log.substr(0, 200);
  EXPECT_NE(log.find("\nExperiment builtin:hypercube-4\n"), std::string::npos);
  EXPECT_NE(log.find(" is the random seed\n"), std::string::npos);
  EXPECT_NE(log.find("2 runs per planner\n"), std::string::npos);
  EXPECT_NE(log.find("2 planners\n"), std::string::npos);
  EXPECT_NE(log.find("geometric_PRM\n"), std::string::npos);
  EXPECT_NE(log.find("geometric_RRTConnect\n"), std::string::npos);
  EXPECT_NE(log.find("certified BOOLEAN\n"), std::string::npos);

  const nlohmann::json json = nlohmann::json::parse(read(options.jsonPath));
  EXPECT_EQ(json.at("problem"), "builtin:hypercube-4");
  ASSERT_EQ(json.at("planners").size(), 2u);
  const double slack = 1.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& p = json.at("planners").at(i);
    EXPECT_EQ(p.at("name"), options.planners[i]);
    EXPECT_EQ(p.at("runs"), 2);
    ASSERT_EQ(p.at("times").size(), 2u);
    for (double t : p.at("times")) {
      EXPECT_GE(t, 0.0);
      EXPECT_LE(t, options.timeLimit + slack);
    }
    EXPECT_LE(p.at("median_time").get<double>(), options.timeLimit + slack);
    EXPECT_EQ(p.at("solved").get<unsigned>(), result.planners[i].solved);
  }
  // Both solve this easy corridor; a failure here means runs were not extracted.
  EXPECT_GT(result.planners[1].solved, 0u);
  EXPECT_TRUE(result.planners[1].median_path_length.has_value());
}

TEST_F(BenchmarkTest, CountsARunWhosePathFailsCertificationAsUnsolved) {
  qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-4");
  problem.certify = [](const ompl::geometric::PathGeometric&) {
    return qmp::problem::Certificate{false, 0.001, 1, "segment 0 collides"};
  };
  qb::BenchOptions options = twoPlanners(1, 5.0);
  options.planners = {"rrtconnect"};
  const qb::BenchResult result = qb::runBenchmark(problem, options);
  ASSERT_EQ(result.planners.size(), 1u);
  const qb::PlannerSummary& s = result.planners[0];
  EXPECT_EQ(s.solved, 0u);
  EXPECT_EQ(s.uncertified, 1u);
  EXPECT_EQ(s.certifyRetries, 0u);  // no segment to drop: nothing to retry
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("segment 0 collides"), std::string::npos);
  EXPECT_DOUBLE_EQ(s.times[0], options.timeLimit);
}

// Every planner, QMP too, certifies and retries inside its run: here the
// first path of every run fails (at its middle segment) and the second is
// the problem's own certificate.
TEST_F(BenchmarkTest, RetriesAPathThatFailsCertificationAndRecordsTheRetries) {
  qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-4");
  auto calls = std::make_shared<unsigned>(0);
  problem.certify = qmp::problem::Certifier::stoppable(
      [calls, real = problem.certify](const ompl::geometric::PathGeometric& path,
                                      const qmp::problem::Certifier::Stop& stop) {
        if ((*calls)++ % 2 == 1) return real(path, stop);
        qmp::problem::Certificate c;
        c.segment = static_cast<int>((path.getStateCount() - 1) / 2);
        c.reason = "segment " + std::to_string(c.segment) + " collides (test)";
        return c;
      });
  qb::BenchOptions options = twoPlanners(2, 60.0);
  options.planners = {"qmp", "prm", "rrtconnect"};
  options.logPath = path("bench.log");
  options.jsonPath = path("bench.json");
  const qb::BenchResult result = qb::runBenchmark(problem, options);
  EXPECT_EQ(*calls, 2 * options.planners.size() * options.runs);

  const std::string log = read(options.logPath);
  EXPECT_NE(log.find("certify retries INTEGER\n"), std::string::npos);
  EXPECT_NE(log.find("certification time REAL\n"), std::string::npos);
  const nlohmann::json json = nlohmann::json::parse(read(options.jsonPath));
  ASSERT_EQ(json.at("planners").size(), options.planners.size());
  for (const auto& p : json.at("planners")) {
    const std::string name = p.at("name");
    EXPECT_EQ(p.at("solved"), 2) << name;
    EXPECT_EQ(p.at("uncertified"), 0) << name;
    EXPECT_EQ(p.at("certify_retries"), 2) << name;
    EXPECT_EQ(p.at("certify_restarts"), 0) << name;
    EXPECT_EQ(p.at("retries"), nlohmann::json::array({1, 1})) << name;
    EXPECT_EQ(p.at("solved_flags"), nlohmann::json::array({true, true})) << name;
  }
}

TEST_F(BenchmarkTest, AnOptimizingPlannerLeavesAShareOfTheLimitToCertification) {
  // QMP* improves its path until the planning time is up (1.5 s of 2 s),
  // so that the certification of the path it ends with fits in.
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-4");
  qb::BenchOptions options = twoPlanners(1, 2.0);
  options.planners = {"qmpstar"};
  const qb::BenchResult result = qb::runBenchmark(problem, options);
  ASSERT_EQ(result.planners.size(), 1u);
  const qb::PlannerSummary& s = result.planners[0];
  EXPECT_EQ(s.solved, 1u);
  EXPECT_EQ(s.uncertified, 0u);
  for (const std::string& note : s.notes) ADD_FAILURE() << note;
  for (const double t : s.times) EXPECT_LT(t, options.timeLimit);
}

// The builtin problems set up their certifier's SpaceInformation on the full
// level's space after the level's own, and StateSpace::setup() replaces the
// space's projections: the level's copied "projection.cellsize.*" parameters
// then read freed projections. Benchmark reads them into the log (once in the
// setup, once per planner), which crashed, or logged a dead projection's cell
// sizes, until runBenchmark re-copied them from the space.
TEST_F(BenchmarkTest, LogsTheLiveProjectionsCellSizesForEveryPlanner) {
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-8");
  qb::BenchOptions options = twoPlanners(2, 0.2);
  options.planners = {"qmp", "est", "kpiece", "rrtconnect", "prm"};
  options.logPath = path("bench.log");
  const qb::BenchResult result = qb::runBenchmark(problem, options);
  ASSERT_EQ(result.planners.size(), options.planners.size());

  std::map<std::string, std::string> live;
  problem.full()->getStateSpace()->params().getParams(live);
  std::map<std::string, std::string> expected;
  for (const auto& [key, value] : live)
    if (key.rfind("projection.cellsize.", 0) == 0) expected[key] = value;
  ASSERT_FALSE(expected.empty()) << "the space of R^8 has no default projection";

  // "key = value" lines: the setup's settings, then each planner's common properties.
  std::istringstream log(read(options.logPath));
  std::map<std::string, unsigned> seen;
  for (std::string line; std::getline(log, line);) {
    if (line.rfind("projection.cellsize.", 0) != 0) continue;
    const auto eq = line.find(" = ");
    ASSERT_NE(eq, std::string::npos) << line;
    const std::string key = line.substr(0, eq);
    ASSERT_EQ(expected.count(key), 1u) << line;
    EXPECT_EQ(line.substr(eq + 3), expected[key]) << key;
    ++seen[key];
  }
  for (const auto& [key, value] : expected)
    EXPECT_EQ(seen[key], 1 + options.planners.size()) << key;
}

TEST_F(BenchmarkTest, RejectsAnUnknownPlannerBeforeAnyRun) {
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-4");
  qb::BenchOptions options = twoPlanners(1, 1.0);
  options.planners = {"prm", "nosuch"};
  options.logPath = path("bench.log");
  EXPECT_THROW(qb::runBenchmark(problem, options), qmp::InputError);
  EXPECT_FALSE(fs::exists(options.logPath));
}

TEST_F(BenchmarkTest, RejectsZeroRunsAndANonPositiveTimeLimit) {
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-4");
  qb::BenchOptions zeroRuns = twoPlanners(0, 1.0);
  EXPECT_THROW(qb::runBenchmark(problem, zeroRuns), qmp::InputError);
  qb::BenchOptions noTime = twoPlanners(1, 0.0);
  EXPECT_THROW(qb::runBenchmark(problem, noTime), qmp::InputError);
}

TEST(BenchmarkTable, HasAHeaderAndOneRowPerPlanner) {
  qb::BenchResult result;
  result.problem = "builtin:hypercube-4";
  result.timeLimit = 2.0;
  result.seed = 7;
  qb::PlannerSummary solved;
  solved.name = "prm";
  solved.runs = 2;
  solved.solved = 2;
  solved.median_time = 0.25;
  solved.median_path_length = 3.5;
  qb::PlannerSummary unsolved;
  unsolved.name = "est";
  unsolved.runs = 2;
  unsolved.median_time = 2.0;
  result.planners = {solved, unsolved};
  const std::string table = qb::formatTable(result);
  EXPECT_NE(table.find("median time"), std::string::npos) << table;
  EXPECT_NE(table.find("prm              2       2            0.250          3.500"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("est              2       0            2.000              -"),
            std::string::npos)
      << table;
}

TEST(BenchmarkJson, WritesNullForAMissingMedianLength) {
  qb::BenchResult result;
  result.problem = "p";
  qb::PlannerSummary s;
  s.name = "est";
  s.runs = 1;
  s.times = {2.0};
  s.lengths = {std::nullopt};
  result.planners = {s};
  const nlohmann::json json = nlohmann::json::parse(qb::toJson(result));
  EXPECT_TRUE(json.at("planners").at(0).at("median_path_length").is_null());
  EXPECT_TRUE(json.at("planners").at(0).at("lengths").at(0).is_null());
}
