// Runs the built `qmp` binary as a user would, and checks exit codes,
// messages and the files it writes.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../problem/arm_problem.h"
#include "qmp/bench/planner_arena.h"
#include "qmp/problem/builtin.h"

namespace fs = std::filesystem;

namespace {

struct CliRun {
  int exitCode{-1};
  std::string out, err;
};

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("qmp_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `qmp ARGS` in the test's directory, so default outputs land there.
  CliRun qmp(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = "cd '" + dir_.string() + "' && '" + QMP_CLI_PATH + "' " + args +
                                " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    CliRun run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = read(out);
    run.err = read(err);
    return run;
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

/// One line on stderr: no stack trace, no OMPL noise after it.
bool isOneLine(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

}  // namespace

TEST_F(Cli, AnUnknownOptionExitsWith2AndNamesIt) {
  const CliRun r = qmp("plan builtin:hypercube-4 --bogus");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
}

TEST_F(Cli, NoSubcommandExitsWith2) {
  const CliRun r = qmp("");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("subcommand"), std::string::npos) << r.err;
}

TEST_F(Cli, HelpExitsWith0AndListsThePlanners) {
  const CliRun r = qmp("plan --help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("rrtconnect"), std::string::npos) << r.out;
}

TEST_F(Cli, AnUnknownPlannerExitsWith2AndNamesIt) {
  const CliRun r = qmp("plan builtin:hypercube-4 --planner rrtsharp --quiet");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("'rrtsharp'"), std::string::npos) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
}

TEST_F(Cli, ANonNumericRunCountExitsWith2AndNamesTheOption) {
  const CliRun r = qmp("bench builtin:hypercube-4 --runs abc");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--runs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("abc"), std::string::npos) << r.err;
}

TEST_F(Cli, ZeroRunsExitWith2AndSeedZeroIsAccepted) {
  EXPECT_EQ(qmp("bench builtin:hypercube-4 --runs 0").exitCode, 2);
  EXPECT_EQ(qmp("plan builtin:hypercube-4 --seed 0 --quiet").exitCode, 0);
}

TEST_F(Cli, AnUnknownBuiltinExitsWith2AndNamesIt) {
  const CliRun r = qmp("plan builtin:nosuch --quiet");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("builtin:nosuch"), std::string::npos) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
}

TEST_F(Cli, AProblemFileThatCannotBeReadExitsWith2AndNamesIt) {
  const CliRun r = qmp("plan no/such/problem.yaml --quiet");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no/such/problem.yaml"), std::string::npos) << r.err;
}

TEST_F(Cli, AMalformedOrUnknownParamExitsWith2AndNamesIt) {
  const CliRun noValue = qmp("plan builtin:hypercube-4 --planner rrtconnect --param range");
  EXPECT_EQ(noValue.exitCode, 2);
  EXPECT_NE(noValue.err.find("KEY=VALUE"), std::string::npos) << noValue.err;
  const CliRun unknown = qmp("plan builtin:hypercube-4 --planner rrtconnect --param rnage=0.1");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_NE(unknown.err.find("'rnage'"), std::string::npos) << unknown.err;
}

TEST_F(Cli, PlanWithRrtConnectWritesACertifiedPathFromStartToGoal) {
  const std::string output = path("out.json");
  const CliRun r =
      qmp("plan builtin:hypercube-6 --planner rrtconnect --seed 1 --time-limit 60 --quiet "
          "--output '" +
          output + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("rrtconnect: solved"), std::string::npos) << r.out;

  const nlohmann::json json = nlohmann::json::parse(read(output));
  EXPECT_EQ(json.at("status"), "solved");
  EXPECT_EQ(json.at("planner"), "rrtconnect");
  EXPECT_EQ(json.at("problem"), "builtin:hypercube-6");
  EXPECT_TRUE(json.at("certified").get<bool>());
  EXPECT_GT(json.at("length").get<double>(), 0.0);
  ASSERT_EQ(json.at("coordinates").size(), 6u);
  const auto& waypoints = json.at("waypoints");
  ASSERT_GE(waypoints.size(), 2u);
  for (const auto& w : waypoints) EXPECT_EQ(w.size(), 6u);
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-6");
  EXPECT_EQ(waypoints.front().get<std::vector<double>>(), problem.start);
  EXPECT_EQ(waypoints.back().get<std::vector<double>>(), problem.goal);
  ASSERT_EQ(json.at("levels").size(), 1u);
  EXPECT_GT(json.at("levels").at(0).at("vertices").get<int>(), 0);
}

TEST_F(Cli, PlanWithQmpReportsEveryLevelsGraph) {
  const std::string output = path("out.json");
  const CliRun r =
      qmp("plan builtin:hypercube-6 --planner qmp --seed 1 --quiet --output '" + output + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("level vertices: R2="), std::string::npos) << r.out;
  const nlohmann::json json = nlohmann::json::parse(read(output));
  EXPECT_EQ(json.at("status"), "solved");
  EXPECT_TRUE(json.at("certified").get<bool>());
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-6");
  ASSERT_EQ(json.at("levels").size(), problem.levels.size());
  for (std::size_t k = 0; k < problem.levels.size(); ++k) {
    EXPECT_EQ(json.at("levels").at(k).at("name"), problem.levels[k].name);
    EXPECT_GT(json.at("levels").at(k).at("vertices").get<int>(), 0);
  }
  EXPECT_EQ(json.at("waypoints").front().get<std::vector<double>>(), problem.start);
  EXPECT_EQ(json.at("waypoints").back().get<std::vector<double>>(), problem.goal);
}

TEST_F(Cli, APlanThatRunsOutOfTimeExitsWith1AndSaysSo) {
  const std::string output = path("out.json");
  const CliRun r =
      qmp("plan builtin:hypercube-20 --planner lazyprm --time-limit 0.000001 --seed 1 "
          "--quiet --output '" +
          output + "'");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("not solved: no path found within"), std::string::npos) << r.err;
  const nlohmann::json json = nlohmann::json::parse(read(output));
  EXPECT_EQ(json.at("status"), "timeout");
  EXPECT_TRUE(json.at("waypoints").empty());
  EXPECT_FALSE(json.at("certified").get<bool>());
}

TEST_F(Cli, PlanWritesPathJsonByDefault) {
  const CliRun r = qmp("plan builtin:hypercube-4 --planner rrtconnect --seed 2 --quiet");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "path.json"));
}

TEST_F(Cli, BenchPrintsATableAndWritesTheLogAndJson) {
  const CliRun r =
      qmp("bench builtin:hypercube-4 --planners qmp,rrtconnect --runs 2 --time-limit 2 "
          "--seed 1 --quiet --log run.log --json run.json");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("rrtconnect"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("qmp"), std::string::npos) << r.out;
  EXPECT_NE(read(dir_ / "run.log").find("\nExperiment builtin:hypercube-4\n"), std::string::npos);
  const nlohmann::json json = nlohmann::json::parse(read(dir_ / "run.json"));
  ASSERT_EQ(json.at("planners").size(), 2u);
  EXPECT_EQ(json.at("planners").at(0).at("runs"), 2);
  EXPECT_EQ(json.at("seed"), 1);
}

TEST_F(Cli, LevelsPrintsTheDoubleLsSphereAndBodyWithTheirSpacesAndTheNestingCheck) {
  const CliRun r = qmp(std::string("levels '") + QMP_SOURCE_DIR + "/examples/double_l.yaml'");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("double-l: 2 levels"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1. sphere  sphere   R3  dimension 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2. full    full     SE3  dimension 6"), std::string::npos) << r.out;
  // The delta-inflated sphere sticks out of the body on purpose.
  EXPECT_NE(r.out.find("nesting: level 1 is not inside level 2: the sphere sticks out"),
            std::string::npos)
      << r.out;
}

TEST_F(Cli, LevelsPrintsTheKukaArmsR5AndR7) {
  const CliRun r =
      qmp(std::string("levels '") + QMP_SOURCE_DIR + "/benchmarks/kuka/kuka_primitive.yaml'");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("arm-to-forearm  subset   R5  dimension 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("full     R7  dimension 7"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nesting: level 1 is part of the robot of level 2"), std::string::npos)
      << r.out;
}

TEST_F(Cli, LevelsOfAMissingMalformedOrNonNestingFileExitWith2AndNameIt) {
  const CliRun missing = qmp("levels no/such/problem.yaml");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("no/such/problem.yaml"), std::string::npos) << missing.err;
  EXPECT_TRUE(missing.out.empty()) << missing.out;

  std::ofstream(path("typo.yaml")) << "name: x\nrobt:\n  urdf: a.urdf\n";
  const CliRun typo = qmp("levels typo.yaml");
  EXPECT_EQ(typo.exitCode, 2);
  EXPECT_NE(typo.err.find("typo.yaml:2:1: unknown key 'robt'"), std::string::npos) << typo.err;
  EXPECT_TRUE(isOneLine(typo.err)) << typo.err;

  std::ofstream(path("crossed.yaml"))
      << "robot:\n  urdf: " << QMP_SOURCE_DIR
      << "/benchmarks/kuka/kuka_lwr_windshield_primitive.urdf\n  base: fixed\n"
         "levels:\n  - joints: [lwr_arm_0_joint, lwr_arm_1_joint]\n"
         "  - joints: [lwr_arm_0_joint, lwr_arm_2_joint]\n  - full\n"
         "start: {joints: {}}\ngoal: {joints: {lwr_arm_0_joint: 1}}\n";
  const CliRun crossed = qmp("levels crossed.yaml");
  EXPECT_EQ(crossed.exitCode, 2);
  EXPECT_NE(crossed.err.find("levels 1 and 2 do not nest: joint 'lwr_arm_1_joint'"),
            std::string::npos)
      << crossed.err;
}

TEST_F(Cli, PlanSimplifiesTheCertifiedPathByDefaultAndReportsBothLengths) {
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:planar-arm");
  bool shorter = false;
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string output = path("out" + std::to_string(seed) + ".json");
    const CliRun r = qmp("plan builtin:planar-arm --seed " + std::to_string(seed) +
                         " --quiet --output '" + output + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find(" (raw "), std::string::npos) << r.out;
    const nlohmann::json json = nlohmann::json::parse(read(output));
    ASSERT_TRUE(json.at("certified").get<bool>());
    const double length = json.at("length").get<double>();
    const double raw = json.at("raw_length").get<double>();
    EXPECT_LE(length, raw + 1e-9) << "seed " << seed;
    EXPECT_GE(json.at("simplify_time").get<double>(), 0.0);
    if (json.at("simplified").get<bool>()) {
      EXPECT_FALSE(json.contains("simplify_note"));
    } else {
      EXPECT_EQ(length, raw);
      EXPECT_NE(json.at("simplify_note").get<std::string>().find("failed certification"),
                std::string::npos);
    }
    shorter = shorter || length < raw - 1e-6;
    // The reported path, simplified or not, still joins start and goal.
    EXPECT_EQ(json.at("waypoints").front().get<std::vector<double>>(), problem.start);
    EXPECT_EQ(json.at("waypoints").back().get<std::vector<double>>(), problem.goal);
  }
  EXPECT_TRUE(shorter) << "no seed's path got shorter";
}

TEST_F(Cli, PlanNoSimplifyReportsTheRawPath) {
  const std::string output = path("out.json");
  const CliRun r =
      qmp("plan builtin:planar-arm --seed 3 --no-simplify --quiet --output '" + output + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("not simplified"), std::string::npos) << r.out;
  const nlohmann::json json = nlohmann::json::parse(read(output));
  EXPECT_TRUE(json.at("certified").get<bool>());
  EXPECT_FALSE(json.at("simplified").get<bool>());
  EXPECT_EQ(json.at("length").get<double>(), json.at("raw_length").get<double>());
  EXPECT_EQ(json.at("simplify_time").get<double>(), 0.0);
}

TEST_F(Cli, BenchWritesThePlannerArenaDatabaseAndTheBoxPlotBesideTheLog) {
  if (qmp::bench::findExecutable(qmp::bench::kStatisticsTool).empty())
    GTEST_SKIP() << qmp::bench::kStatisticsTool << " is not installed (Debian package ompl-demos)";
  const CliRun r =
      qmp("bench builtin:planar-arm --planners qmp,rrtconnect --runs 2 --time-limit 5 --seed 1");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(read(dir_ / "bench.log").find("\nExperiment builtin:planar-arm\n"), std::string::npos);
  const std::string db = read(dir_ / "bench.db");
  EXPECT_GT(db.size(), 100u);
  EXPECT_EQ(db.rfind("SQLite format 3", 0), 0u);
  const std::string svg = read(dir_ / "bench.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 80);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find(">qmp</text>"), std::string::npos);
  EXPECT_NE(svg.find(">rrtconnect</text>"), std::string::npos);
  EXPECT_NE(r.err.find("wrote bench.db"), std::string::npos) << r.err;
}

TEST_F(Cli, BenchWithoutOmplDemosStopsBeforeTheRunsAndSaysToInstallIt) {
  // The tool is looked up on PATH; the shell and qmp are started by full path.
  struct RestorePath {
    std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
    ~RestorePath() { ::setenv("PATH", saved.c_str(), 1); }
  } restore;
  ::setenv("PATH", (dir_ / "empty").c_str(), 1);
  const CliRun r = qmp("bench builtin:planar-arm --planners rrtconnect --runs 1 --seed 1");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("ompl-demos"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'bench.db'"), std::string::npos) << r.err;
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bench.log"));
  // With the database skipped, the same run needs no tool.
  const CliRun skipped =
      qmp("bench builtin:planar-arm --planners rrtconnect --runs 1 --seed 1 --db ''");
  EXPECT_EQ(skipped.exitCode, 0) << skipped.out << skipped.err;
}

// The bad inputs of a problem file, as a user meets them: each exits with 2
// and prints one line, "qmp: error: FILE: FIELD: what", with nothing on
// stdout and no crash.
namespace {

using qmp::test::armProblem;
using qmp::test::kErrorData;

class CliErrors : public Cli {
 protected:
  /// Writes `text` as `file` in the test's folder, runs `qmp SUBCOMMAND
  /// file OPTIONS` and expects exit 2 with one line on stderr that starts
  /// with "qmp: error: " + `start` and contains every one of `parts`.
  void expectError(const std::string& file, const std::string& text, const std::string& start,
                   const std::vector<std::string>& parts, const std::string& subcommand = "plan",
                   const std::string& options = "--quiet --time-limit 1") const {
    std::ofstream(path(file)) << text;
    const CliRun r = qmp(subcommand + " " + file + " " + options);
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(isOneLine(r.err)) << r.err;
    EXPECT_EQ(r.err.rfind("qmp: error: " + start, 0), 0u) << r.err;
    for (const std::string& part : parts)
      EXPECT_NE(r.err.find(part), std::string::npos) << part << " in " << r.err;
  }
};

}  // namespace

TEST_F(CliErrors, TheArmProblemItselfPlans) {
  std::ofstream(path("arm.yaml")) << armProblem();
  const CliRun r = qmp("plan arm.yaml --quiet --planner rrtconnect --seed 1");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
}

TEST_F(CliErrors, AMissingUrdfOrMeshNamesTheFieldAndThePath) {
  expectError("urdf.yaml", armProblem({{kErrorData + "arm.urdf", "gone.urdf"}}),
              "urdf.yaml:1:15: robot.urdf: file not found: ", {path("gone.urdf")});
  expectError("mesh.yaml",
              armProblem({{"{name: post, box: [0.2, 0.2, 1]", "{name: shelf, mesh: gone.stl"}}),
              "mesh.yaml:", {"world[0].mesh: file not found: ", path("gone.stl")});
}

TEST_F(CliErrors, MalformedYamlNamesTheLine) {
  expectError("bad.yaml", "robot: {urdf: " + kErrorData + "arm.urdf}\nstart: [1, 2\ngoal: {}\n",
              "bad.yaml:", {"malformed YAML"});
}

TEST_F(CliErrors, AMalformedUrdfNamesTheFieldTheUrdfAndItsLine) {
  expectError("urdf.yaml", armProblem({{"arm.urdf", "malformed.urdf"}}),
              "urdf.yaml: robot.urdf: ", {kErrorData + "malformed.urdf (line 3)", "malformed XML"});
}

TEST_F(CliErrors, AMalformedMeshNamesTheFieldTheObstacleAndTheMesh) {
  expectError(
      "mesh.yaml",
      armProblem({{"{name: post, box: [0.2, 0.2, 1]",
                   "{name: shelf, mesh: " + kErrorData + "malformed.stl"}}),
      "mesh.yaml: world[0].mesh: ", {"obstacle 'shelf'", "malformed.stl': cannot be read: "});
}

TEST_F(CliErrors, AnEmptyOrDegenerateMeshSaysWhich) {
  std::ofstream(path("empty.stl")).flush();
  expectError("empty.yaml",
              armProblem({{"{name: post, box: [0.2, 0.2, 1]", "{name: shelf, mesh: empty.stl"}}),
              "empty.yaml: world[0].mesh: ", {"obstacle 'shelf'", "empty.stl': cannot be read"});
  expectError("facets.yaml",
              armProblem({{"{name: post, box: [0.2, 0.2, 1]",
                           "{name: shelf, mesh: " + kErrorData + "no_facets.stl"}}),
              "facets.yaml: world[0].mesh: ", {"the file contains no triangles"});
  expectError("flat.yaml",
              armProblem({{"{name: post, box: [0.2, 0.2, 1]",
                           "{name: shelf, mesh: " + kErrorData + "degenerate.obj"}}),
              "flat.yaml: world[0].mesh: ", {"the mesh is degenerate"});
  expectError("link.yaml",
              "robot: {urdf: " + kErrorData +
                  "degenerate_link.urdf}\nstart: {joints: {j: 0}}\ngoal: {joints: {j: 1}}\n",
              "link.yaml: robot.urdf: ", {"link 'base'", "the mesh is degenerate"});
}

TEST_F(CliErrors, AnUnknownJointLinkOrKeyIsNamed) {
  expectError("joint.yaml", armProblem({{"elbow: 0}", "wrist: 0}"}}),
              "joint.yaml: start.joints: ", {"unknown joint 'wrist'"});
  expectError("srdf.yaml", armProblem({{"arm.urdf}", "arm.urdf, srdf: ghost.srdf}"}}),
              "srdf.yaml:", {"robot.srdf: file not found: "});
  expectError("link.yaml",
              armProblem({{"arm.urdf}", "arm.urdf, srdf: " + kErrorData + "ghost.srdf}"}}),
              "link.yaml: robot.srdf: ", {"link 'ghost'"});
  expectError("sphere.yaml",
              "robot: {urdf: " + kErrorData +
                  "arm.urdf, base: floating}\nlevels: [{sphere: {link: nolink}}, full]\n"
                  "start: {base: {xyz: [0, 0, 2]}}\ngoal: {base: {xyz: [1, 0, 2]}}\n",
              "sphere.yaml: levels[0].sphere.link: ", {"unknown link 'nolink'"});
  expectError("key.yaml", armProblem({{"world:", "planer: {name: qmp}\nworld:"}}),
              "key.yaml:2:1: ", {"unknown key 'planer' at the top level"});
}

TEST_F(CliErrors, AStartOrGoalOutOfBoundsNamesTheJointOrAxis) {
  expectError("limits.yaml", armProblem({{"elbow: 0.5", "elbow: -3.5"}}),
              "limits.yaml: goal.joints: ", {"joint 'elbow' = -3.5 is outside its limits [-3, 3]"});
  expectError("base.yaml",
              "robot: {urdf: " + kErrorData +
                  "arm.urdf, base: floating, bounds: {min: [-3, -3, -3], max: [3, 3, 3]}}\n"
                  "start: {base: {xyz: [0, -4, 2]}}\ngoal: {base: {xyz: [1, 0, 2]}}\n",
              "base.yaml: start.base: ", {"y = -4 is outside the base bounds [-3, 3]"});
}

TEST_F(CliErrors, AStartOrGoalInCollisionSaysWhichLinksCollideWithWhat) {
  expectError("start.yaml", armProblem({{"shoulder: 0,", "shoulder: 1.5707963,"}}),
              "start.yaml: start: ", {"in collision: link 'lower' touches obstacle 'post'"});
  expectError("goal.yaml", armProblem({{"elbow: 0.5", "elbow: 3"}}),
              "goal.yaml: goal: ", {"in collision: link 'base' touches link 'lower'"});
  // The other subcommands stop on the same line.
  expectError("bench.yaml", armProblem({{"elbow: 0.5", "elbow: 3"}}),
              "bench.yaml: goal: ", {"link 'base' touches link 'lower'"}, "bench",
              "--runs 1 --quiet");
  expectError("levels.yaml", armProblem({{"elbow: 0.5", "elbow: 3"}}),
              "levels.yaml: goal: ", {"link 'base' touches link 'lower'"}, "levels", "");
}

TEST_F(CliErrors, LevelsThatDoNotNestNameBothLevels) {
  expectError("crossed.yaml",
              armProblem({{"world:", "levels: [{joints: [elbow]}, {joints: [shoulder]}]\nworld:"}}),
              "crossed.yaml: levels: ",
              {"levels 1 and 2 do not nest: joint 'elbow' of level 1 is missing from level 2"});
  expectError("space.yaml",
              armProblem({{"world:", "levels:\n  - {urdf: " + kErrorData +
                                         "arm.urdf, space: SE3}\n  - full\nworld:"}}),
              "space.yaml: levels[0].space: ",
              {"declares SE3 (dimension 6), but the level's robot moves in R2 (dimension 2)"});
}

TEST_F(Cli, TwoPlansWithTheProblemFilesSeedWriteTheSameWaypoints) {
  const std::string example = std::string(QMP_SOURCE_DIR) + "/examples/double_l.yaml";
  std::string waypoints[2];
  for (int run = 0; run < 2; ++run) {
    const std::string output = path("run" + std::to_string(run) + ".json");
    const CliRun r = qmp("plan '" + example + "' --quiet --output '" + output + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json json = nlohmann::json::parse(read(output));
    EXPECT_EQ(json.at("seed"), 1);
    EXPECT_TRUE(json.at("simplified").get<bool>());
    waypoints[run] = json.at("waypoints").dump();
  }
  EXPECT_EQ(waypoints[0], waypoints[1]);
}
