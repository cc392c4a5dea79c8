// Sharded runs, their merge, OMPL's log format and campaign files.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "qmp/bench/benchmark.h"
#include "qmp/bench/box_plot.h"
#include "qmp/bench/campaign.h"
#include "qmp/bench/merge.h"
#include "qmp/bench/ompl_log.h"
#include "qmp/error.h"
#include "qmp/problem/builtin.h"

namespace fs = std::filesystem;
namespace qb = qmp::bench;

namespace {

template <typename F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const qmp::InputError& e) {
    return e.what();
  }
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::vector<qb::BenchProblem> builtins(const std::vector<std::string>& names) {
  std::vector<qb::BenchProblem> problems;
  for (const std::string& name : names)
    problems.push_back({name, [name] { return qmp::problem::makeBuiltin(name); }});
  return problems;
}

/// Two easy problems that every run solves in milliseconds: solved flags
/// then do not depend on the machine's speed. The limit only stops a run
/// that went wrong.
qb::BenchOptions easyCampaign() {
  qb::BenchOptions options;
  options.planners = {"qmp", "rrtconnect"};
  options.runs = 3;
  options.timeLimit = 30.0;
  options.seed = 11;
  options.quiet = true;
  return options;
}

const std::vector<std::string> kProblems = {"builtin:hypercube-4", "builtin:planar-arm"};

std::vector<qb::SourcedLog> shardLogs(unsigned shards) {
  std::vector<qb::SourcedLog> logs;
  for (unsigned k = 0; k < shards; ++k) {
    qb::BenchOptions options = easyCampaign();
    options.shardIndex = k;
    options.shardCount = shards;
    const auto exps = qb::runCampaign(builtins(kProblems), options);
    for (std::size_t p = 0; p < exps.size(); ++p)
      logs.push_back({"shard-" + std::to_string(k) + "." + std::to_string(p) + ".log", exps[p]});
  }
  return logs;
}

/// The log text through the writer and the reader, as merge sees a file.
qb::LogExperiment roundTrip(const qb::LogExperiment& exp) {
  std::stringstream s;
  EXPECT_TRUE(qb::writeLog(s, exp));
  return qb::readLog(s, "memory.log");
}

}  // namespace

TEST(RunSeed, DependsOnEveryFieldOfTheTripleAndTheBaseSeed) {
  const std::uint32_t s = qb::runSeed(7, "builtin:planar-arm", "qmp", 3);
  EXPECT_EQ(s, qb::runSeed(7, "builtin:planar-arm", "qmp", 3));
  EXPECT_NE(s, qb::runSeed(8, "builtin:planar-arm", "qmp", 3));
  EXPECT_NE(s, qb::runSeed(7, "builtin:hypercube-4", "qmp", 3));
  EXPECT_NE(s, qb::runSeed(7, "builtin:planar-arm", "prm", 3));
  EXPECT_NE(s, qb::runSeed(7, "builtin:planar-arm", "qmp", 4));
  std::set<std::uint32_t> seeds;
  for (unsigned r = 0; r < 1000; ++r) {
    const std::uint32_t x = qb::runSeed(1, "p", "q", r);
    EXPECT_GE(x, 1u);
    EXPECT_LE(x, 2147483647u);
    seeds.insert(x);
  }
  EXPECT_EQ(seeds.size(), 1000u);
}

TEST(OmplLog, WritesWhatItReadsAndNamesTheLineOfAnError) {
  qb::LogExperiment exp;
  exp.name = "builtin:planar-arm";
  exp.properties["problem index INTEGER"] = "0";
  exp.host = "node1";
  exp.startTime = "2026-01-02 03:04:05";
  exp.setupInfo = "setup line\n";
  exp.cpuInfo = "cpu line\n";
  exp.seed = 12345678901234ull;
  exp.timeLimit = 2.5;
  exp.memoryLimit = 4096;
  exp.runCount = 2;
  exp.totalDuration = 1.25;
  exp.enums = {"status|a|b"};
  qb::LogPlanner p;
  p.name = "geometric_QMP";
  p.common = {{"range", "0.5"}};
  p.runs = {{{"time REAL", "0.1"}, {"solved BOOLEAN", "1"}}, {{"time REAL", "0.2"}}};
  p.hasProgress = true;
  p.progressNames = {"time REAL"};
  p.progress = {"0.1,;", ""};
  exp.planners = {p};
  std::stringstream text;
  ASSERT_TRUE(qb::writeLog(text, exp));
  EXPECT_TRUE(contains(text.str(),
                       "\n2 properties for each run\nsolved BOOLEAN\ntime REAL\n2 runs\n"
                       "1; 0.1; \n; 0.2; \n"))
      << text.str();
  const qb::LogExperiment back = qb::readLog(text, "x.log");
  EXPECT_EQ(back.name, exp.name);
  EXPECT_EQ(back.properties, exp.properties);
  EXPECT_EQ(back.seed, exp.seed);
  EXPECT_EQ(back.setupInfo, exp.setupInfo);
  EXPECT_EQ(back.cpuInfo, exp.cpuInfo);
  EXPECT_DOUBLE_EQ(back.timeLimit, 2.5);
  EXPECT_EQ(back.runCount, 2u);
  EXPECT_EQ(back.enums, exp.enums);
  ASSERT_EQ(back.planners.size(), 1u);
  EXPECT_EQ(back.planners[0].runs, p.runs);
  EXPECT_EQ(back.planners[0].common, p.common);
  EXPECT_EQ(back.planners[0].progress, p.progress);

  std::string broken = text.str();
  broken.replace(broken.find("2 runs per planner"), 18, "two runs per planner");
  std::istringstream in(broken);
  const std::string message = inputError([&] { qb::readLog(in, "x.log"); });
  EXPECT_TRUE(contains(message, "x.log: line ")) << message;
  EXPECT_TRUE(contains(message, "two runs per planner")) << message;
}

TEST(NumberedPath, InsertsTheIndexBeforeTheExtensionForSeveral) {
  EXPECT_EQ(qb::numberedPath("out/bench.log", 0, 1), "out/bench.log");
  EXPECT_EQ(qb::numberedPath("out/bench.log", 1, 2), "out/bench.1.log");
  EXPECT_EQ(qb::numberedPath("out.d/bench", 0, 2), "out.d/bench.0");
}

TEST(Shards, RunEachTripleOnceWithTheSeedOfAnUnshardedRun) {
  const std::vector<qb::LogExperiment> whole = qb::runCampaign(builtins(kProblems), easyCampaign());
  const std::vector<qb::SourcedLog> logs = shardLogs(3);

  // Shard 1 of 3 has the triples i = 1, 4, 7, 10 of the 12: (problem, planner, run).
  std::set<std::string> shard1;
  for (const auto& log : logs)
    if (log.source.rfind("shard-1.", 0) == 0)
      for (const auto& summary : qb::summarize(log.exp).planners)
        for (unsigned r : summary.runIndices)
          shard1.insert(log.exp.name + " " + summary.name + " " + std::to_string(r));
  EXPECT_EQ(shard1,
            (std::set<std::string>{"builtin:hypercube-4 qmp 1", "builtin:hypercube-4 rrtconnect 1",
                                   "builtin:planar-arm qmp 1", "builtin:planar-arm rrtconnect 1"}));

  std::vector<qb::SourcedLog> read;
  for (const auto& log : logs) read.push_back({log.source, roundTrip(log.exp)});
  const std::vector<qb::LogExperiment> merged = qb::mergeLogs(read);
  ASSERT_EQ(merged.size(), whole.size());
  for (std::size_t p = 0; p < whole.size(); ++p) {
    EXPECT_EQ(merged[p].name, whole[p].name);
    EXPECT_EQ(merged[p].properties, whole[p].properties);
    EXPECT_EQ(merged[p].runCount, whole[p].runCount);
    const qb::BenchResult a = qb::summarize(whole[p]), b = qb::summarize(merged[p]);
    ASSERT_EQ(a.planners.size(), 2u);
    ASSERT_EQ(b.planners.size(), 2u);
    for (std::size_t l = 0; l < 2; ++l) {
      const qb::PlannerSummary &x = a.planners[l], &y = b.planners[l];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.runIndices, (std::vector<unsigned>{0, 1, 2}));
      EXPECT_EQ(y.runIndices, x.runIndices);
      EXPECT_EQ(y.seeds, x.seeds);
      EXPECT_EQ(y.solvedFlags, x.solvedFlags);
      EXPECT_EQ(x.solved, 3u) << whole[p].name << " " << x.name;
      // A run stops at its first solution: the same seed, the same path,
      // whichever runs the process made before.
      EXPECT_EQ(y.lengths, x.lengths) << whole[p].name << " " << x.name;
      for (std::size_t r = 0; r < 3; ++r)
        EXPECT_EQ(x.seeds[r], qb::runSeed(11, whole[p].name, x.name, static_cast<unsigned>(r)));
    }
  }

  // The merged logs read back the same as the merged experiments.
  std::stringstream text;
  ASSERT_TRUE(qb::writeLog(text, merged[0]));
  EXPECT_EQ(qb::summarize(qb::readLog(text, "m.log")).planners[1].seeds,
            qb::summarize(merged[0]).planners[1].seeds);
}

TEST(Shards, MergeRefusesMissingDuplicatedAndForeignShards) {
  const std::vector<qb::SourcedLog> logs = shardLogs(2);
  std::vector<qb::SourcedLog> missing(logs.begin(), logs.begin() + 2);  // shard 0 only
  std::string message = inputError([&] { qb::mergeLogs(missing); });
  EXPECT_TRUE(contains(message, "is in none of the logs")) << message;

  std::vector<qb::SourcedLog> twice = logs;
  twice.push_back(logs[0]);
  twice.back().source = "again.log";
  message = inputError([&] { qb::mergeLogs(twice); });
  EXPECT_TRUE(contains(message, "is in both")) << message;
  EXPECT_TRUE(contains(message, "again.log")) << message;

  std::vector<qb::SourcedLog> foreign = logs;
  foreign[1].exp.seed = 99;
  message = inputError([&] { qb::mergeLogs(foreign); });
  EXPECT_TRUE(contains(message, "different campaigns")) << message;
  EXPECT_TRUE(contains(message, "random seed")) << message;

  qb::LogExperiment plain = logs[0].exp;
  plain.properties.clear();
  message = inputError([&] { qb::mergeLogs({{"plain.log", plain}}); });
  EXPECT_TRUE(contains(message, "plain.log")) << message;
  EXPECT_TRUE(contains(message, "not a log of 'qmp bench'")) << message;
}

TEST(Shards, RejectAShardThatDoesNotExist) {
  qb::BenchOptions options = easyCampaign();
  options.shardIndex = 2;
  options.shardCount = 2;
  const std::string message =
      inputError([&] { qb::runCampaign(builtins({"builtin:planar-arm"}), options); });
  EXPECT_TRUE(contains(message, "0 <= K < N")) << message;
}

namespace {

class CampaignFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("qmp_campaign_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) const {
    const std::string path = (dir_ / "paper.yaml").string();
    std::ofstream(path) << text;
    return path;
  }

  fs::path dir_;
};

const char* const kCampaign =
    "problems: [builtin:planar-arm, problem.yaml]\n"
    "planners: [qmp, rrtconnect]\n"
    "runs: 10\n"
    "time_limit: 60\n"
    "seed: 5\n"
    "params:\n  qmp: {epsilon: 0.1}\n"
    "slurm: {partition: short, mem: 4G}\n";

}  // namespace

TEST_F(CampaignFile, ReadsProblemsRelativeToItsFolder) {
  std::ofstream(dir_ / "problem.yaml") << "not read here\n";
  const qb::Campaign c = qb::loadCampaign(write(kCampaign));
  EXPECT_EQ(c.name, "paper");
  ASSERT_EQ(c.problems.size(), 2u);
  EXPECT_EQ(c.problems[0], "builtin:planar-arm");
  EXPECT_EQ(c.problems[1], (dir_ / "problem.yaml").string());
  EXPECT_EQ(c.planners, (std::vector<std::string>{"qmp", "rrtconnect"}));
  EXPECT_EQ(c.runs, 10u);
  EXPECT_DOUBLE_EQ(c.timeLimit, 60.0);
  EXPECT_EQ(c.seed, 5u);
  EXPECT_EQ(c.params.at("qmp").at("epsilon"), "0.1");
  EXPECT_EQ(c.slurm.partition, "short");
  EXPECT_EQ(c.triples(), 40u);
}

TEST_F(CampaignFile, NamesTheFileAndTheFieldOfAnError) {
  std::ofstream(dir_ / "problem.yaml") << "x\n";
  const auto error = [this](const std::string& text) {
    const std::string path = write(text);
    return inputError([&] { qb::loadCampaign(path); });
  };
  const std::string base = kCampaign;
  std::string m = error(base + "colour: red\n");
  EXPECT_TRUE(contains(m, "paper.yaml: colour: unknown key")) << m;
  m = error("problems: [builtin:planar-arm]\nplanners: [qmp]\nruns: 2\ntime_limit: 1\n");
  EXPECT_TRUE(contains(m, "paper.yaml: seed: missing")) << m;
  m = error("problems: [builtin:planar-arm]\nplanners: [qmp]\nruns: -2\ntime_limit: 1\nseed: 1\n");
  EXPECT_TRUE(contains(m, "runs: expected a positive integer")) << m;
  m = error("problems: [nosuch.yaml]\nplanners: [qmp]\nruns: 2\ntime_limit: 1\nseed: 1\n");
  EXPECT_TRUE(contains(m, "problems: no problem file")) << m;
  m = error(
      "problems: [builtin:planar-arm]\nplanners: [qmp]\nruns: 2\ntime_limit: 1\nseed: 1\n"
      "params: {prm: {x: 1}}\n");
  EXPECT_TRUE(contains(m, "params.prm: unknown key")) << m;
}

TEST_F(CampaignFile, SlurmScriptsRunOneShardPerArrayTaskAndMergeAfterThem) {
  std::ofstream(dir_ / "problem.yaml") << "x\n";
  const qb::Campaign c = qb::loadCampaign(write(kCampaign));
  // 40 runs in 4 shards: 10 runs of 60 s each, 1.25 x 600 s + 50 s + 300 s = 1100 s -> 19 min.
  EXPECT_EQ(qb::shardTime(c, 4), "0-00:19:00");
  qb::CampaignLayout layout;
  layout.outDir = "/data/out";
  const qb::SlurmScripts s = qb::slurmScripts(c, 4, "/opt/qmp", layout);
  for (const char* line :
       {"#SBATCH --array=0-3\n", "#SBATCH --cpus-per-task=1\n", "#SBATCH --time=0-00:19:00\n",
        "#SBATCH --output=/data/out/logs/shard-%a.out\n", "#SBATCH --partition=short\n",
        "#SBATCH --mem=4G\n", "--shard \\\n  \"${SLURM_ARRAY_TASK_ID}\"/4 \\\n",
        "/data/out/shards/shard-\"${SLURM_ARRAY_TASK_ID}\".log", "qmp:epsilon=0.1"})
    EXPECT_TRUE(contains(s.array, line)) << line << "\n" << s.array;
  EXPECT_TRUE(contains(s.merge, "/data/out/shards/shard-3.1.log")) << s.merge;
  EXPECT_TRUE(contains(s.merge, "--db \\\n  /data/out/campaign.db")) << s.merge;
  EXPECT_TRUE(contains(s.submit, "--dependency=afterok:\"$array\" merge.sbatch")) << s.submit;
  EXPECT_EQ(qb::shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(qb::shellQuote(""), "''");
}

TEST(BoxPlots, StackOnePanelPerProblem) {
  qb::BenchResult a;
  a.problem = "first";
  a.timeLimit = 1.0;
  qb::PlannerSummary s;
  s.name = "qmp";
  s.runs = 2;
  s.solved = 2;
  s.times = {0.1, 0.2};
  a.planners = {s};
  qb::BenchResult b = a;
  b.problem = "second";
  const std::string svg = qb::boxPlotsSvg({a, b});
  std::size_t panels = 0, boxes = 0;
  for (std::size_t at = svg.find("<svg "); at != std::string::npos; at = svg.find("<svg ", at + 1))
    ++panels;
  for (std::size_t at = svg.find("class=\"box\""); at != std::string::npos;
       at = svg.find("class=\"box\"", at + 1))
    ++boxes;
  EXPECT_EQ(panels, 3u);  // the document and two panels
  EXPECT_EQ(boxes, 2u);
  EXPECT_TRUE(contains(svg, "<svg y=\"440")) << svg.substr(0, 400);
  EXPECT_EQ(qb::boxPlotsSvg({a}), qb::boxPlotSvg(a));
}
