// Tests of the problem-file readers: YAML (qmp's own) and .cfg (OMPL.app).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "qmp/error.h"
#include "qmp/problem/spec_cfg.h"
#include "qmp/problem/spec_yaml.h"

namespace qmp::problem {
namespace {

namespace fs = std::filesystem;

const std::string kData = QMP_SOURCE_DIR "/tests/problem/data/spec/";
const double kPi = 3.14159265358979323846;

std::string normal(const std::string& p) { return fs::path(p).lexically_normal().string(); }

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes `text` as problem.yaml (or `file`) in a folder of its own for
/// this test, so that tests can run in parallel.
std::string writeProblem(const std::string& text, const std::string& file = "problem.yaml") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "qmp_spec_test" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::create_directories(dir);
  const fs::path path = dir / file;
  std::ofstream(path) << text;
  return path.string();
}

/// The head of a valid problem for a fixed-base robot, to which a test
/// appends the part it breaks.
std::string fixedRobot() { return "robot:\n  urdf: " + kData + "dummy.urdf\n"; }
std::string fixedStates() { return "start: {joints: {a: 0}}\ngoal: {joints: {a: 1}}\n"; }

std::string yamlError(const std::string& path) {
  try {
    loadProblemYaml(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return {};
}

std::string cfgError(const std::string& path) {
  try {
    loadProblemCfg(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return {};
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

/// Every reader error is one line that names the file.
void expectOneLineNaming(const std::string& message, const std::string& file) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_HAS(message, file);
}

void expectMaps(const Eigen::Quaterniond& q, const Eigen::Vector3d& from,
                const Eigen::Vector3d& to) {
  EXPECT_TRUE((q * from).isApprox(to, 1e-9)) << (q * from).transpose();
}

TEST(ProblemYaml, DoubleLExampleParsesToItsValues) {
  const ProblemSpec spec = loadProblemYaml(kData + "double_l.yaml");
  EXPECT_EQ(spec.name, "double-l-wall");
  EXPECT_EQ(spec.sourcePath, kData + "double_l.yaml");
  EXPECT_FALSE(spec.fromCfg);
  EXPECT_EQ(spec.robot.urdf, normal(kData + "double_l.urdf"));
  EXPECT_TRUE(fs::path(spec.robot.urdf).is_absolute());
  EXPECT_EQ(spec.robot.base, robot::BaseType::Floating);
  ASSERT_TRUE(spec.robot.bounds.has_value());
  EXPECT_TRUE(spec.robot.bounds->min.isApprox(Eigen::Vector3d(-2.5, -1.5, -1.5)));
  EXPECT_TRUE(spec.robot.bounds->max.isApprox(Eigen::Vector3d(2.5, 1.5, 1.5)));

  EXPECT_FALSE(spec.autoLevels);
  ASSERT_EQ(spec.levels.size(), 2u);
  EXPECT_EQ(spec.levels[0].kind, LevelSpec::Kind::Sphere);
  EXPECT_FALSE(spec.levels[0].disk);
  EXPECT_EQ(spec.levels[0].name, "centre");
  EXPECT_EQ(spec.levels[0].link, "body");
  ASSERT_TRUE(spec.levels[0].radius.has_value());
  EXPECT_DOUBLE_EQ(*spec.levels[0].radius, 0.05);
  EXPECT_EQ(spec.levels[1].kind, LevelSpec::Kind::Full);

  ASSERT_EQ(spec.world.size(), 4u);
  EXPECT_EQ(spec.world[0].kind, ShapeSpec::Kind::Box);
  EXPECT_EQ(spec.world[0].name, "wall-top");
  EXPECT_TRUE(spec.world[0].size.isApprox(Eigen::Vector3d(0.1, 3.0, 1.2)));
  EXPECT_TRUE(spec.world[0].pose.xyz.isApprox(Eigen::Vector3d(0, 0, 0.9)));
  EXPECT_TRUE(spec.world[3].pose.rotation.isApprox(Eigen::Quaterniond::Identity()));

  EXPECT_TRUE(spec.start.hasBase);
  EXPECT_TRUE(spec.start.base.xyz.isApprox(Eigen::Vector3d(-1.5, 0, 0)));
  expectMaps(spec.start.base.rotation, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  EXPECT_TRUE(spec.goal.base.rotation.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_TRUE(spec.start.joints.empty());

  EXPECT_EQ(spec.planner.name, "qmp");
  EXPECT_DOUBLE_EQ(spec.planner.timeLimit, 10.0);
  EXPECT_EQ(spec.planner.seed, std::optional<std::uint64_t>(1));
  EXPECT_EQ(spec.planner.motionResolution, std::optional<double>(0.01));
  EXPECT_FALSE(spec.benchmark.has_value());
  EXPECT_TRUE(spec.notices.empty());
}

TEST(ProblemYaml, DocsShowTheTestedDoubleLExampleVerbatim) {
  const std::string docs = readText(QMP_SOURCE_DIR "/docs/problem-format.md");
  const std::string example = readText(kData + "double_l.yaml");
  ASSERT_FALSE(example.empty());
  EXPECT_NE(docs.find(example), std::string::npos)
      << "docs/problem-format.md must contain tests/problem/data/spec/double_l.yaml verbatim";
  const std::string urdf = readText(kData + "double_l.urdf");
  EXPECT_NE(docs.find(urdf), std::string::npos)
      << "docs/problem-format.md must contain tests/problem/data/spec/double_l.urdf verbatim";
}

TEST(ProblemYaml, EveryKeyParsesWithPathsResolvedAgainstTheFile) {
  const ProblemSpec spec = loadProblemYaml(kData + "everything.yaml");
  EXPECT_EQ(spec.name, "everything");  // the file's stem
  EXPECT_EQ(spec.robot.srdf, normal(kData + "dummy.srdf"));
  ASSERT_EQ(spec.robot.packagePath.size(), 2u);
  EXPECT_EQ(spec.robot.packagePath[0], normal(kData + "meshes"));
  EXPECT_EQ(spec.robot.packagePath[1], normal(kData + "."));
  EXPECT_TRUE(spec.robot.bounds->min.isApprox(Eigen::Vector3d(-1, -2, -3)));
  EXPECT_EQ(spec.worldUrdf, normal(kData + "dummy.urdf"));

  ASSERT_EQ(spec.levels.size(), 5u);
  const LevelSpec& coarse = spec.levels[0];
  EXPECT_EQ(coarse.kind, LevelSpec::Kind::Urdf);
  EXPECT_EQ(coarse.name, "coarse");
  EXPECT_EQ(coarse.urdf, normal(kData + "dummy.urdf"));
  EXPECT_EQ(coarse.space, "SE3xR4");
  const std::vector<SpaceFactor> factors{{SpaceFactor::Kind::SE3, 6}, {SpaceFactor::Kind::R, 4}};
  EXPECT_EQ(coarse.spaceFactors, factors);
  EXPECT_EQ(coarse.delta, std::optional<double>(1.5));
  EXPECT_EQ(spec.levels[1].kind, LevelSpec::Kind::Subset);
  EXPECT_EQ(spec.levels[1].firstJoints, 2);
  EXPECT_TRUE(spec.levels[1].joints.empty());
  EXPECT_EQ(spec.levels[2].joints, (std::vector<std::string>{"shoulder", "elbow"}));
  EXPECT_EQ(spec.levels[3].kind, LevelSpec::Kind::Sphere);
  EXPECT_EQ(spec.levels[3].radius, std::optional<double>(0.25));
  EXPECT_TRUE(spec.levels[3].link.empty());
  EXPECT_FALSE(spec.levels[3].delta.has_value());
  EXPECT_EQ(spec.levels[4].kind, LevelSpec::Kind::Full);

  ASSERT_EQ(spec.world.size(), 4u);
  EXPECT_EQ(spec.world[0].kind, ShapeSpec::Kind::Sphere);
  EXPECT_DOUBLE_EQ(spec.world[0].size.x(), 0.5);
  // rpy (pi/2, 0, pi/2) is Rz(pi/2) Rx(pi/2): x goes to y, y goes to z.
  expectMaps(spec.world[0].pose.rotation, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  expectMaps(spec.world[0].pose.rotation, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(spec.world[1].kind, ShapeSpec::Kind::Cylinder);
  EXPECT_TRUE(spec.world[1].size.isApprox(Eigen::Vector3d(0.2, 1.5, 0)));
  // [x, y, z, w] = [0, 0, s, s]: a quarter turn about z.
  expectMaps(spec.world[1].pose.rotation, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  EXPECT_EQ(spec.world[2].kind, ShapeSpec::Kind::Mesh);
  EXPECT_EQ(spec.world[2].meshPath, normal(kData + "meshes/wall.stl"));
  EXPECT_TRUE(spec.world[2].scale.isApprox(Eigen::Vector3d::Constant(0.001)));
  EXPECT_EQ(spec.world[3].meshPath, normal(kData + "meshes/robot.stl"));
  EXPECT_TRUE(spec.world[3].scale.isApprox(Eigen::Vector3d(1, 2, 3)));

  EXPECT_TRUE(spec.start.base.rotation.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_DOUBLE_EQ(spec.start.joints.at("shoulder"), 0.5);
  EXPECT_DOUBLE_EQ(spec.start.joints.at("elbow"), -1.0);
  // An unnormalised quaternion is normalised.
  EXPECT_NEAR(spec.goal.base.rotation.norm(), 1.0, 1e-12);
  expectMaps(spec.goal.base.rotation, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());

  EXPECT_EQ(spec.planner.name, "prm");
  EXPECT_DOUBLE_EQ(spec.planner.timeLimit, 2.5);
  EXPECT_EQ(spec.planner.seed, std::optional<std::uint64_t>(42));
  EXPECT_EQ(spec.planner.parameters.at("max_nearest_neighbors"), "10");
  EXPECT_EQ(spec.planner.parameters.at("lazy"), "true");
  ASSERT_TRUE(spec.benchmark.has_value());
  EXPECT_DOUBLE_EQ(spec.benchmark->timeLimit, 1.0);
  EXPECT_DOUBLE_EQ(spec.benchmark->memLimit, 512.0);
  EXPECT_EQ(spec.benchmark->runCount, 4u);
  EXPECT_EQ(spec.benchmark->planners, (std::vector<std::string>{"qmp", "prm"}));
}

TEST(ProblemYaml, PlanarBaseReadsXYThetaAndADiskLevel) {
  const ProblemSpec spec = loadProblemYaml(kData + "planar.yaml");
  EXPECT_EQ(spec.robot.base, robot::BaseType::Planar);
  EXPECT_TRUE(spec.robot.bounds->max.isApprox(Eigen::Vector3d(1, 1, 0)));
  ASSERT_EQ(spec.levels.size(), 2u);
  EXPECT_TRUE(spec.levels[0].disk);
  EXPECT_FALSE(spec.levels[0].radius.has_value());
  EXPECT_TRUE(spec.start.base.xyz.isApprox(Eigen::Vector3d(0.5, -0.5, 0)));
  expectMaps(spec.start.base.rotation, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  EXPECT_TRUE(spec.goal.base.rotation.isApprox(Eigen::Quaterniond::Identity()));
}

TEST(ProblemYaml, AutoLevelsAndDefaultsForAFixedBase) {
  const ProblemSpec spec = loadProblemYaml(kData + "fixed_auto.yaml");
  EXPECT_TRUE(spec.autoLevels);
  EXPECT_TRUE(spec.levels.empty());
  EXPECT_EQ(spec.robot.base, robot::BaseType::Fixed);
  EXPECT_FALSE(spec.robot.bounds.has_value());
  EXPECT_FALSE(spec.start.hasBase);
  EXPECT_TRUE(spec.world.empty());
  EXPECT_EQ(spec.planner.name, "qmp");
  EXPECT_DOUBLE_EQ(spec.planner.timeLimit, 10.0);
  EXPECT_FALSE(spec.planner.seed.has_value());
  EXPECT_FALSE(spec.planner.motionResolution.has_value());
}

TEST(ProblemYaml, ALevelListWithoutFullGetsTheFullRobotAppended) {
  const std::string path = writeProblem(fixedRobot() + "levels:\n  - joints: 1\n" + fixedStates());
  const ProblemSpec spec = loadProblemYaml(path);
  ASSERT_EQ(spec.levels.size(), 2u);
  EXPECT_EQ(spec.levels[0].kind, LevelSpec::Kind::Subset);
  EXPECT_EQ(spec.levels[1].kind, LevelSpec::Kind::Full);
}

TEST(ProblemYamlErrors, UnknownTopLevelKeyIsNamedWithItsLine) {
  const std::string path = writeProblem(fixedRobot() + fixedStates() + "robt: {}\n");
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml:5:1:");
  EXPECT_HAS(e, "unknown key 'robt' at the top level");
  EXPECT_HAS(e, "known: name, robot,");
}

TEST(ProblemYamlErrors, UnknownPlannerKeyListsTheKnownOnes) {
  const std::string path =
      writeProblem(fixedRobot() + fixedStates() + "planner:\n  tme_limit: 3\n");
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml");
  EXPECT_HAS(e,
             "unknown key 'tme_limit' in planner (known: name, time_limit, seed, "
             "motion_resolution, parameters)");
}

TEST(ProblemYamlErrors, UnknownKeyDeepInsideAShapeNamesItsPlace) {
  const std::string path = writeProblem(fixedRobot() + fixedStates() +
                                        "world:\n  - box: [1, 1, 1]\n    pose: {xyz: [0, 0, 0], "
                                        "rpyy: [0, 0, 0]}\n");
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml");
  EXPECT_HAS(e, "unknown key 'rpyy' in world[0].pose");
}

TEST(ProblemYamlErrors, StringWhereANumberBelongsNamesTheField) {
  const std::string path =
      writeProblem(fixedRobot() + fixedStates() + "planner: {time_limit: ten}\n");
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml");
  EXPECT_HAS(e, "planner.time_limit: expected a number, got 'ten'");
}

TEST(ProblemYamlErrors, ShortListForABoxNamesTheShape) {
  const std::string path =
      writeProblem(fixedRobot() + fixedStates() + "world:\n  - {name: a, box: [1, 1]}\n");
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml");
  EXPECT_HAS(e, "world[0].box: expected a list of 3 numbers");
}

TEST(ProblemYamlErrors, NonNumericJointValueNamesTheJoint) {
  const std::string path = writeProblem(fixedRobot() + "start: {joints: {elbow: up}}\n" +
                                        "goal: {joints: {elbow: 0}}\n");
  EXPECT_HAS(yamlError(path), "start.joints.elbow: expected a number, got 'up'");
}

TEST(ProblemYamlErrors, MissingFileIsNamed) {
  const std::string e = yamlError(kData + "no_such_problem.yaml");
  expectOneLineNaming(e, "no_such_problem.yaml");
  EXPECT_HAS(e, "cannot open");
}

TEST(ProblemYamlErrors, MalformedYamlReportsLineAndColumn) {
  const std::string path = writeProblem(fixedRobot() + "start: [1, 2\ngoal: {}\n");
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml:");
  EXPECT_HAS(e, "malformed YAML: ");
  // yaml-cpp stops at the unclosed list, on line 3 or 4 depending on its lookahead.
  const bool onLine3or4 = e.find("problem.yaml:3:") != std::string::npos ||
                          e.find("problem.yaml:4:") != std::string::npos;
  EXPECT_TRUE(onLine3or4) << e;
}

TEST(ProblemYamlErrors, AnEmptyFileOrATopLevelListIsNamed) {
  const std::string empty = yamlError(writeProblem(""));
  expectOneLineNaming(empty, "problem.yaml");
  EXPECT_HAS(empty, "the problem file is empty");
  const std::string list = yamlError(writeProblem("- robot\n- start\n", "list.yaml"));
  expectOneLineNaming(list, "list.yaml:1:1:");
  EXPECT_HAS(list, "the top level: expected a map of keys");
}

TEST(ProblemYamlErrors, MissingStartIsNamed) {
  const std::string path = writeProblem(fixedRobot() + "goal: {joints: {a: 1}}\n");
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml");
  EXPECT_HAS(e, "missing required field start");
}

TEST(ProblemYamlErrors, MissingRobotUrdfIsNamed) {
  const std::string path = writeProblem("robot: {base: fixed}\n" + fixedStates());
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml:1:");
  EXPECT_HAS(e, "missing required field robot.urdf");
}

TEST(ProblemYamlErrors, UrdfThatDoesNotExistNamesFieldAndPath) {
  const std::string path = writeProblem("robot: {urdf: nowhere.urdf}\n" + fixedStates());
  const std::string e = yamlError(path);
  expectOneLineNaming(e, "problem.yaml");
  EXPECT_HAS(e, "robot.urdf: file not found: ");
  EXPECT_HAS(e, (fs::path(path).parent_path() / "nowhere.urdf").string());
}

TEST(ProblemYamlErrors, MeshThatDoesNotExistNamesFieldAndPath) {
  const std::string path =
      writeProblem(fixedRobot() + fixedStates() + "world:\n  - mesh: gone.stl\n");
  const std::string e = yamlError(path);
  EXPECT_HAS(e, "world[0].mesh: file not found: ");
  EXPECT_HAS(e, "gone.stl");
}

TEST(ProblemYamlErrors, FullLevelBeforeTheEndIsRejected) {
  const std::string path =
      writeProblem(fixedRobot() + "levels: [full, {joints: 1}]\n" + fixedStates());
  EXPECT_HAS(yamlError(path), "levels[0]: the full robot must be the last level");
}

TEST(ProblemYamlErrors, SphereLevelNeedsAFloatingBase) {
  const std::string path = writeProblem(fixedRobot() + "levels: [sphere]\n" + fixedStates());
  EXPECT_HAS(yamlError(path), "levels[0]: a sphere level needs robot.base floating");
}

TEST(ProblemYamlErrors, UnreadableSpaceDeclarationIsNamed) {
  const std::string path = writeProblem(fixedRobot() + "levels:\n  - urdf: " + kData +
                                        "dummy.urdf\n    space: SE3xQ4\n" + fixedStates());
  EXPECT_HAS(yamlError(path), "levels[0].space: cannot read space 'SE3xQ4'");
}

TEST(ProblemYamlErrors, LevelWithTwoKindsIsRejected) {
  const std::string path =
      writeProblem(fixedRobot() + "levels:\n  - {joints: 1, full: true}\n" + fixedStates());
  EXPECT_HAS(yamlError(path), "levels[0]: a level needs exactly one of");
}

TEST(ProblemYamlErrors, BothRpyAndQuaternionIsRejected) {
  const std::string path = writeProblem(
      fixedRobot() + fixedStates() +
      "world:\n  - box: [1, 1, 1]\n    pose: {rpy: [0, 0, 0], quaternion: [0, 0, 0, 1]}\n");
  EXPECT_HAS(yamlError(path), "world[0].pose: give either rpy or quaternion, not both");
}

TEST(ProblemYamlErrors, BaseOfAFixedRobotIsRejected) {
  const std::string path =
      writeProblem(fixedRobot() + "start: {base: {xyz: [0, 0, 0]}}\ngoal: {}\n");
  EXPECT_HAS(yamlError(path), "start.base: the robot's base is fixed");
}

TEST(ProblemYamlErrors, MissingBaseOfAFloatingRobotIsNamed) {
  const std::string path = writeProblem("robot: {urdf: " + kData + "dummy.urdf, base: floating}\n" +
                                        "start: {base: {xyz: [0, 0, 0]}}\ngoal: {joints: {}}\n");
  EXPECT_HAS(yamlError(path), "missing required field goal.base");
}

TEST(ProblemYamlErrors, UnknownBaseTypeListsTheKnownOnes) {
  const std::string path =
      writeProblem("robot: {urdf: " + kData + "dummy.urdf, base: flying}\n" + fixedStates());
  EXPECT_HAS(yamlError(path), "robot.base: unknown base 'flying' (known: fixed, planar, floating)");
}

TEST(ProblemYamlErrors, DuplicateKeyIsRejected) {
  const std::string path =
      writeProblem(fixedRobot() + fixedStates() + "planner: {seed: 1, seed: 2}\n");
  EXPECT_HAS(yamlError(path), "duplicate key 'seed' in planner");
}

TEST(ProblemYamlErrors, NegativeSeedIsRejected) {
  const std::string path = writeProblem(fixedRobot() + fixedStates() + "planner: {seed: -1}\n");
  EXPECT_HAS(yamlError(path), "planner.seed: expected a whole number");
}

TEST(ProblemYaml, SeedZeroAndTheLargestSeedAndTimeLimitAreAccepted) {
  const ProblemSpec spec = loadProblemYaml(
      writeProblem(fixedRobot() + fixedStates() + "planner: {seed: 0, time_limit: 1e7}\n"));
  EXPECT_EQ(spec.planner.seed, std::optional<std::uint64_t>(0));
  EXPECT_DOUBLE_EQ(spec.planner.timeLimit, 1e7);
  EXPECT_EQ(
      loadProblemYaml(
          writeProblem(fixedRobot() + fixedStates() + "planner: {seed: 4294967295}\n", "max.yaml"))
          .planner.seed,
      std::optional<std::uint64_t>(4294967295u));
}

TEST(ProblemYamlErrors, SeedAndTimeLimitBeyondTheirLargestValuesAreRejected) {
  expectOneLineNaming(
      yamlError(writeProblem(fixedRobot() + fixedStates() + "planner: {seed: 4294967296}\n")),
      "planner.seed: expected a whole number from 0 to 4294967295");
  expectOneLineNaming(
      yamlError(
          writeProblem(fixedRobot() + fixedStates() + "planner: {time_limit: 1e10}\n", "t.yaml")),
      "planner.time_limit: at most 1e7 seconds");
}

TEST(ProblemYamlErrors, NamesThatAreNotUtf8AreRejectedButPathsMayHoldAnyBytes) {
  expectOneLineNaming(yamlError(writeProblem("name: \"a\xff\"\n" + fixedRobot() + fixedStates())),
                      "problem.yaml:1:7: name: not valid UTF-8");
  // An overlong encoding and a lone continuation byte are not UTF-8 either.
  expectOneLineNaming(
      yamlError(
          writeProblem(fixedRobot() + fixedStates() + "planner: {name: \"\xc0\xaf\"}\n", "o.yaml")),
      "planner.name: not valid UTF-8");
  const std::string odd = writeProblem(fixedRobot() + fixedStates(), "odd\x80\xfe.yaml");
  const ProblemSpec spec = loadProblemYaml(odd);
  EXPECT_EQ(spec.name, "odd\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_EQ(spec.sourcePath, odd);
  const ProblemSpec named = loadProblemYaml(writeProblem(
      "name: \"caf\xc3\xa9 \xe2\x86\x92\"\n" + fixedRobot() + fixedStates(), "u.yaml"));
  EXPECT_EQ(named.name, "caf\xc3\xa9 \xe2\x86\x92");
}

TEST(ProblemYamlErrors, ADirectoryWhereAFileBelongsIsNamedAsOne) {
  const std::string path = writeProblem(fixedRobot() + fixedStates());
  const std::string folder = fs::path(path).parent_path().string();
  expectOneLineNaming(yamlError(folder), "is a directory");
  const std::string text = "robot:\n  urdf: " + folder + "\n" + fixedStates();
  expectOneLineNaming(yamlError(writeProblem(text, "d.yaml")), "robot.urdf: is a directory");
}

TEST(ProblemCfgErrors, ANameThatIsNotUtf8NamesItsLine) {
  const std::string robot = "[problem]\nrobot=" + kData + "meshes/robot.stl\n";
  EXPECT_HAS(cfgError(writeProblem(robot + "name=\xff\n", "n.cfg")),
             "n.cfg:3: [problem] name: not valid UTF-8");
}

TEST(ProblemCfg, ThreeDimensionalFileParsesWithAxisAngleRotations) {
  const ProblemSpec spec = loadProblemCfg(kData + "se3.cfg");
  EXPECT_TRUE(spec.fromCfg);
  EXPECT_FALSE(spec.is2d);
  EXPECT_TRUE(spec.autoLevels);
  EXPECT_EQ(spec.name, "tiny 3-D");
  EXPECT_EQ(spec.robot.base, robot::BaseType::Floating);
  EXPECT_EQ(spec.robotMesh, normal(kData + "meshes/robot.stl"));
  EXPECT_TRUE(spec.robot.urdf.empty());
  ASSERT_EQ(spec.world.size(), 1u);
  EXPECT_EQ(spec.world[0].kind, ShapeSpec::Kind::Mesh);
  EXPECT_EQ(spec.world[0].meshPath, normal(kData + "meshes/wall.stl"));

  EXPECT_TRUE(spec.start.hasBase);
  EXPECT_TRUE(spec.start.base.xyz.isApprox(Eigen::Vector3d(1, 2, 3)));
  // Axis z, pi/2: x goes to y.
  expectMaps(spec.start.base.rotation, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  // Axis (2, 0, 0) is normalised; a half turn about x flips y and z.
  EXPECT_TRUE(spec.goal.base.xyz.isApprox(Eigen::Vector3d(-1, 0, 0.5)));
  expectMaps(spec.goal.base.rotation, Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY());
  expectMaps(spec.goal.base.rotation, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX());

  ASSERT_TRUE(spec.robot.bounds.has_value());
  EXPECT_TRUE(spec.robot.bounds->min.isApprox(Eigen::Vector3d(-5, -6, -7)));
  EXPECT_TRUE(spec.robot.bounds->max.isApprox(Eigen::Vector3d(5, 6, 7)));

  ASSERT_TRUE(spec.benchmark.has_value());
  EXPECT_DOUBLE_EQ(spec.benchmark->timeLimit, 5.0);
  EXPECT_DOUBLE_EQ(spec.benchmark->memLimit, 1000.0);
  EXPECT_EQ(spec.benchmark->runCount, 3u);
  EXPECT_EQ(spec.benchmark->planners, (std::vector<std::string>{"prm", "rrtconnect", "kpiece"}));
}

TEST(ProblemCfg, UnusedKeysAndUnknownPlannersBecomeNotices) {
  const ProblemSpec spec = loadProblemCfg(kData + "se3.cfg");
  const std::vector<std::string> expected{
      "key 'objective' in [problem] ignored", "key 'control' in [problem] ignored",
      "key 'save_paths' in [benchmark] ignored", "unknown planner 'foo' in [planner] ignored"};
  EXPECT_EQ(spec.notices, expected);
}

TEST(ProblemCfg, TwoDimensionalFileIsDetectedAndReadAsSE2) {
  const ProblemSpec spec = loadProblemCfg(kData + "se2.cfg");
  EXPECT_TRUE(spec.is2d);
  EXPECT_EQ(spec.name, "se2");
  EXPECT_EQ(spec.robot.base, robot::BaseType::Planar);
  EXPECT_TRUE(spec.start.base.xyz.isApprox(Eigen::Vector3d(1, 2, 0)));
  const Eigen::AngleAxisd start(spec.start.base.rotation);
  EXPECT_NEAR(start.angle(), 0.5, 1e-12);
  EXPECT_TRUE(start.axis().isApprox(Eigen::Vector3d::UnitZ()));
  const Eigen::AngleAxisd goal(spec.goal.base.rotation);
  EXPECT_NEAR(goal.angle(), 0.5, 1e-12);  // Eigen keeps the angle positive
  EXPECT_TRUE(goal.axis().isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(spec.robot.bounds->min.isApprox(Eigen::Vector3d(-10, -10, 0)));
  EXPECT_FALSE(spec.benchmark.has_value());
  EXPECT_TRUE(spec.notices.empty());
}

TEST(ProblemCfgErrors, MissingRequiredKeyNamesFileAndKey) {
  const std::string path = writeProblem(
      "[problem]\nrobot=" + kData + "meshes/robot.stl\nstart.x=0\nstart.y=0\nstart.theta=0\n",
      "missing.cfg");
  const std::string e = cfgError(path);
  expectOneLineNaming(e, "missing.cfg:1:");
  EXPECT_HAS(e, "[problem] missing required key goal.x");
}

TEST(ProblemCfgErrors, BadNumberNamesItsLineAndKey) {
  const std::string path =
      writeProblem("[problem]\nrobot=" + kData + "meshes/robot.stl\nstart.x=zero\n", "bad.cfg");
  EXPECT_HAS(cfgError(path), "bad.cfg:3: [problem] start.x: expected a number, got 'zero'");
}

TEST(ProblemCfgErrors, MeshThatDoesNotExistNamesKeyAndPath) {
  const std::string path = writeProblem("[problem]\nrobot=gone.dae\n", "gone.cfg");
  const std::string e = cfgError(path);
  expectOneLineNaming(e, "gone.cfg:2:");
  EXPECT_HAS(e, "[problem] robot: file not found: ");
  EXPECT_HAS(e, "gone.dae");
}

TEST(ProblemCfgErrors, MissingFileIsNamed) {
  EXPECT_HAS(cfgError(kData + "no_such.cfg"), "no_such.cfg: cannot open the problem file");
}

TEST(ProblemCfgErrors, LineWithoutEqualsIsRejected) {
  const std::string path = writeProblem("[problem]\nrobot\n", "noeq.cfg");
  EXPECT_HAS(cfgError(path), "noeq.cfg:2: expected key=value, got 'robot'");
}

}  // namespace
}  // namespace qmp::problem
