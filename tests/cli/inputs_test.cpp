// The CLI on inputs at their limits: `qmp check` on saved and tampered
// paths, seed 0, the largest time limit, file names that are not UTF-8,
// and output files that are never left half written.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../problem/arm_problem.h"
#include "cli_run.h"

namespace fs = std::filesystem;

namespace {

using qmp::test::QmpRun;
using qmp::test::readFile;

class CliInputs : public ::testing::Test {
 protected:
  CliInputs() : dir_(::testing::UnitTest::GetInstance()->current_test_info()->name()) {}
  QmpRun qmp(const std::string& args) const { return qmp::test::runQmp(dir_.path(), args); }
  fs::path path(const std::string& name) const { return dir_.path() / name; }
  nlohmann::json json(const std::string& name) const {
    return nlohmann::json::parse(readFile(path(name)));
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }

  qmp::test::ScratchDir dir_;
};

const std::string kDoubleL = std::string("'") + QMP_SOURCE_DIR + "/examples/double_l.yaml'";

TEST_F(CliInputs, CheckAcceptsTheSavedDoubleLPathAndNamesTheSegmentOfAWaypointMovedIntoTheWall) {
  ASSERT_EQ(qmp("plan " + kDoubleL + " --seed 1 --quiet --output p.json").exitCode, 0);
  const QmpRun ok = qmp("check " + kDoubleL + " p.json");
  EXPECT_EQ(ok.exitCode, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("p.json: valid: "), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("at a step of 0.002 m"), std::string::npos) << ok.out;
  const QmpRun coarse = qmp("check " + kDoubleL + " p.json --step 0.05");
  EXPECT_EQ(coarse.exitCode, 0) << coarse.out << coarse.err;
  EXPECT_NE(coarse.out.find("at a step of 0.05 m"), std::string::npos) << coarse.out;

  nlohmann::json doc = json("p.json");
  ASSERT_GE(doc["waypoints"].size(), 3u);
  // Inside the wall beside the hole: x in [-0.2, 0], y below 0.231.
  doc["waypoints"][1][0] = -0.1;
  doc["waypoints"][1][1] = -5.0;
  doc["waypoints"][1][2] = 0.0;
  write("tampered.json", doc.dump());
  const QmpRun bad = qmp("check " + kDoubleL + " tampered.json");
  EXPECT_EQ(bad.exitCode, 1) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("tampered.json: invalid: segment 0 (state 0 -> 1)"), std::string::npos)
      << bad.err;
  EXPECT_TRUE(bad.out.empty()) << bad.out;

  doc = json("p.json");
  doc["waypoints"][0][0] = 2.5;  // the start is at x = 3
  write("moved_start.json", doc.dump());
  const QmpRun start = qmp("check " + kDoubleL + " moved_start.json");
  EXPECT_EQ(start.exitCode, 1);
  EXPECT_NE(start.err.find("the first waypoint is not the problem's start"), std::string::npos)
      << start.err;
}

TEST_F(CliInputs, CheckAcceptsPathsOfABuiltinAndOfTheArmProblemFile) {
  ASSERT_EQ(qmp("plan builtin:planar-arm --seed 2 --quiet --output b.json").exitCode, 0);
  const QmpRun builtin = qmp("check builtin:planar-arm b.json");
  EXPECT_EQ(builtin.exitCode, 0) << builtin.out << builtin.err;
  write("arm.yaml", qmp::test::armProblem());
  ASSERT_EQ(qmp("plan arm.yaml --seed 1 --planner rrtconnect --quiet --output a.json").exitCode, 0);
  const QmpRun arm = qmp("check arm.yaml a.json");
  EXPECT_EQ(arm.exitCode, 0) << arm.out << arm.err;
  // The arm's path checked against the planar arm: two coordinates each,
  // but another start.
  const QmpRun other = qmp("check builtin:planar-arm a.json");
  EXPECT_EQ(other.exitCode, 1) << other.out << other.err;
}

/// examples/double_l.yaml with its seed replaced, written as `name`.
std::string doubleLWithSeed(const std::string& seed) {
  std::string text = readFile(std::string(QMP_SOURCE_DIR) + "/examples/double_l.yaml");
  const std::string urdf = "urdf: double_l.urdf", oldSeed = "seed: 1";
  text.replace(text.find(urdf), urdf.size(),
               std::string("urdf: ") + QMP_SOURCE_DIR + "/examples/double_l.urdf");
  text.replace(text.find(oldSeed), oldSeed.size(), "seed: " + seed);
  return text;
}

TEST_F(CliInputs, SeedZeroIsAcceptedAndGivesTheSameRunFromTheCommandLineAndFromTheFile) {
  write("seed0.yaml", doubleLWithSeed("0"));
  write("seed7.yaml", doubleLWithSeed("7"));
  ASSERT_EQ(qmp("plan seed7.yaml --seed 0 --quiet --no-simplify --output a.json").exitCode, 0);
  ASSERT_EQ(qmp("plan seed7.yaml --seed 0 --quiet --no-simplify --output b.json").exitCode, 0);
  ASSERT_EQ(qmp("plan seed0.yaml --quiet --no-simplify --output c.json").exitCode, 0);
  EXPECT_EQ(json("a.json")["seed"], 0);
  EXPECT_EQ(json("c.json")["seed"], 0);
  EXPECT_EQ(json("a.json")["waypoints"], json("b.json")["waypoints"]);
  EXPECT_EQ(json("a.json")["waypoints"], json("c.json")["waypoints"]);
  // Seed 0 is a run of its own, not seed 1's.
  ASSERT_EQ(qmp("plan seed7.yaml --seed 1 --quiet --no-simplify --output d.json").exitCode, 0);
  EXPECT_NE(json("a.json")["waypoints"], json("d.json")["waypoints"]);
}

TEST_F(CliInputs, TheLargestTimeLimitIsAcceptedAndDoesNotTimeOutAtOnce) {
  const QmpRun r =
      qmp("plan builtin:hypercube-6 --planner rrtconnect --seed 1 --quiet "
          "--time-limit 1e7 --output p.json");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(json("p.json")["status"], "solved");
  write("p.yaml", qmp::test::armProblem() + "planner: {time_limit: 1e7, seed: 1}\n");
  const QmpRun file = qmp("plan p.yaml --planner rrtconnect --quiet --output q.json");
  EXPECT_EQ(file.exitCode, 0) << file.out << file.err;
}

TEST_F(CliInputs, AProblemFileWhoseNameIsNotUtf8PlansAndItsNameIsWrittenWithReplacements) {
  write("arm\xff.yaml", qmp::test::armProblem());
  const QmpRun r = qmp("plan 'arm\xff.yaml' --planner rrtconnect --seed 1 --quiet --output p.json");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json doc = json("p.json");
  EXPECT_EQ(doc["problem"], "arm\xEF\xBF\xBD");
  EXPECT_EQ(doc["status"], "solved");
  const QmpRun check = qmp("check 'arm\xff.yaml' p.json");
  EXPECT_EQ(check.exitCode, 0) << check.out << check.err;
}

TEST_F(CliInputs, AFailedRunLeavesNoOutputFileAndAnEarlierOneUntouched) {
  const std::string before = "{\"earlier\": true}\n";
  write("p.json", before);
  // The viewer draws problem files only: this fails after the output is opened.
  const QmpRun r = qmp("plan builtin:hypercube-4 --seed 1 --quiet --output p.json --view v.html");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(readFile(path("p.json")), before);
  const QmpRun fresh =
      qmp("plan builtin:hypercube-4 --seed 1 --quiet --output q.json --view v.html");
  EXPECT_EQ(fresh.exitCode, 2);
  EXPECT_FALSE(fs::exists(path("q.json")));
  for (const auto& entry : fs::directory_iterator(dir_.path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

// The planner's parameters are checked against their declared ranges by
// the planner (src/planners): one line naming the parameter, exit 2.
TEST(CliParams, OutOfRangeRejected) {
  const qmp::test::ScratchDir dir("params");
  for (const std::string param :
       {"restriction_share=-1", "epsilon=0", "epsilon=-1", "side_step_tries=-5"}) {
    const std::string key = param.substr(0, param.find('='));
    const QmpRun r =
        qmp::test::runQmp(dir.path(),
                          "plan builtin:hypercube-4 --planner qmp --seed 1 --quiet --time-limit 1 "
                          "--param " +
                              param);
    EXPECT_EQ(r.exitCode, 2) << param << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("'" + key + "'"), std::string::npos) << param << ": " << r.err;
    EXPECT_TRUE(!r.err.empty() && r.err.find('\n') == r.err.size() - 1) << r.err;
  }
}

}  // namespace
