// From problem files to wired problems: levels, start and goal, errors.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "arm_problem.h"
#include "qmp/error.h"
#include "qmp/problem/build.h"
#include "qmp/spaces/quotient_space.h"

namespace fs = std::filesystem;
using qmp::InputError;
using qmp::problem::loadProblemFile;

namespace {

const std::string kExample = std::string(QMP_SOURCE_DIR) + "/examples/double_l.yaml";
const std::string kShared = QMP_SHARED_DIR;

/// Writes a variant of a problem file next to the original (so that its
/// relative paths still resolve) and removes it at the end of the scope.
class Variant {
 public:
  Variant(const std::string& original, const std::string& from, const std::string& to,
          const std::string& suffix) {
    std::ifstream in(original);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("no '" + from + "' in " + original);
    text.replace(at, from.size(), to);
    path_ = fs::path(original).parent_path() /
            (fs::path(original).stem().string() + "." + suffix + ".yaml");
    std::ofstream(path_) << text;
  }
  ~Variant() { fs::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

std::string errorOf(const std::string& path) {
  try {
    loadProblemFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool hasShared() { return fs::exists(kShared + "/assets/panda/panda.urdf"); }

std::string spaceOf(const qmp::problem::Problem& p, std::size_t k) {
  return qmp::spaces::describeSpace(*p.levels[k].si->getStateSpace());
}

}  // namespace

TEST(BuildProblem, TheDefaultExampleGetsAnInscribedSphereLevelThenSE3) {
  const auto p = loadProblemFile(kExample);
  ASSERT_EQ(p.levels.size(), 2u);
  EXPECT_EQ(spaceOf(p, 0), "R3");
  EXPECT_EQ(spaceOf(p, 1), "SE3");
  EXPECT_NE(p.levels[0].description.find("r=0.12"), std::string::npos) << p.levels[0].description;
  EXPECT_TRUE(p.full()->isValid(p.startState().get()));
  EXPECT_TRUE(p.full()->isValid(p.goalState().get()));
  ASSERT_EQ(p.coordinateNames.size(), 7u);
  EXPECT_DOUBLE_EQ(p.epsilon, 0.01);
  // The walls are 0.2 m thick, and so is the robot's thinnest part.
  EXPECT_NEAR(p.levels[1].resolution, 0.2, 1e-9);
}

TEST(BuildProblem, TheDoubleLThroughTheWallOffTheHoleIsInvalid) {
  const auto p = loadProblemFile(kExample);
  auto s = p.startState();
  s = std::vector<double>{-0.1, -3.0, 0.0, 0, 0, 0, 1};
  EXPECT_FALSE(p.full()->isValid(s.get()));
  s = std::vector<double>{-0.75, 0.0, 0.0, 0, 0, 0, 1};  // box C stuck in the hole's edge
  EXPECT_FALSE(p.full()->isValid(s.get()));
}

TEST(BuildProblem, AStartInCollisionNamesTheLinkAndTheObstacle) {
  Variant v(kExample, "xyz: [3, 0, 0]", "xyz: [-0.1, -3, 0]", "start-in-wall");
  const std::string e = errorOf(v.path());
  EXPECT_NE(e.find("start"), std::string::npos) << e;
  EXPECT_NE(e.find("body"), std::string::npos) << e;
  EXPECT_NE(e.find("wall-left-of-hole"), std::string::npos) << e;
  EXPECT_NE(e.find("double_l.start-in-wall.yaml"), std::string::npos) << e;
}

TEST(BuildProblem, AGoalOutOfBoundsIsAnError) {
  Variant v(kExample, "xyz: [-3, -1, 0.45]", "xyz: [-3, -1, 9]", "goal-out-of-bounds");
  const std::string e = errorOf(v.path());
  EXPECT_NE(e.find("goal"), std::string::npos) << e;
  EXPECT_NE(e.find("bounds"), std::string::npos) << e;
}

TEST(BuildProblem, AMissingProblemFileIsAnError) {
  const std::string e = errorOf("/nonexistent/problem.yaml");
  EXPECT_NE(e.find("/nonexistent/problem.yaml"), std::string::npos) << e;
  EXPECT_NE(errorOf(kExample + ".txt").find("not found"), std::string::npos);
}

TEST(BuildProblem, APandaLoadsWithItsSrdfAndGetsChainLevels) {
  if (!hasShared()) GTEST_SKIP() << "no ../shared/assets";
  const fs::path dir = fs::temp_directory_path() / "qmp_build_test_panda";
  fs::create_directories(dir);
  const std::string path = (dir / "panda.yaml").string();
  std::ofstream(path)
      << "robot:\n  urdf: " << kShared << "/assets/panda/panda.urdf\n  srdf: " << kShared
      << "/assets/panda/panda.srdf\n"
      << "world:\n  - box: [0.2, 0.2, 0.2]\n    pose: {xyz: [0, -0.7, 0.3]}\n"
      << "    name: block\n"
      << "start:\n  joints: {panda_joint4: -1.5, panda_joint6: 1.5}\n"
      << "goal:\n  joints: {panda_joint1: 1.0, panda_joint4: -1.5, panda_joint6: 1.5}\n";
  const auto p = loadProblemFile(path);
  ASSERT_EQ(p.levels.size(), 2u);
  EXPECT_EQ(spaceOf(p, 0), "R6");
  EXPECT_EQ(spaceOf(p, 1), "R8");
  EXPECT_DOUBLE_EQ(p.epsilon, 0.1);
  EXPECT_TRUE(p.full()->isValid(p.startState().get()));
  fs::remove_all(dir);
}

TEST(BuildProblem, LevelsThatDoNotNestAreRejectedNamingTheJoint) {
  if (!hasShared()) GTEST_SKIP() << "no ../shared/assets";
  const fs::path dir = fs::temp_directory_path() / "qmp_build_test_nest";
  fs::create_directories(dir);
  const std::string path = (dir / "panda.yaml").string();
  std::ofstream(path)
      << "robot:\n  urdf: " << kShared << "/assets/panda/panda.urdf\n"
      << "levels:\n  - joints: [panda_joint2]\n  - joints: [panda_joint1]\n"
      << "  - full\n"
      << "start:\n  joints: {panda_joint4: -1.5}\ngoal:\n  joints: {panda_joint4: -1.5}\n";
  const std::string e = errorOf(path);
  EXPECT_NE(e.find("do not nest"), std::string::npos) << e;
  EXPECT_NE(e.find("panda_joint2"), std::string::npos) << e;
  fs::remove_all(dir);
}

TEST(BuildProblem, BaxterGetsTheTwoArmTreeLevels) {
  if (!hasShared()) GTEST_SKIP() << "no ../shared/assets";
  const fs::path dir = fs::temp_directory_path() / "qmp_build_test_baxter";
  fs::create_directories(dir);
  const std::string path = (dir / "baxter.yaml").string();
  std::ofstream(path) << "robot:\n  urdf: " << kShared
                      << "/assets/baxter/baxter.urdf\n  srdf: " << kShared
                      << "/assets/baxter/baxter.srdf\n"
                      << "start: {}\ngoal: {}\n";
  const auto p = loadProblemFile(path);
  std::vector<std::string> spaces;
  for (std::size_t k = 0; k < p.levels.size(); ++k) spaces.push_back(spaceOf(p, k));
  EXPECT_EQ(spaces, (std::vector<std::string>{"R5", "R7", "R12", "R14", "R15"}));
  fs::remove_all(dir);
}

// The bad inputs of a problem file, as the problem layer reports them: each
// one line that starts with the problem file and names the field.
namespace {

using qmp::test::armProblem;
using qmp::test::kErrorData;

/// Writes `text` as NAME.yaml in this test's own folder and returns the
/// message of the InputError that building it throws ("" if none).
std::string buildError(const std::string& text, const std::string& name = "arm") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() / ("qmp_build_errors_" + std::string(info->name()));
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << text;
  const std::string e = errorOf(path.string());
  fs::remove_all(dir);
  return e;
}

/// One line that starts with "FILE.yaml: FIELD: " and contains every part.
void expectMessage(const std::string& e, const std::string& fileAndField,
                   const std::vector<std::string>& parts) {
  EXPECT_EQ(e.rfind(fileAndField, 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  for (const auto& part : parts) EXPECT_NE(e.find(part), std::string::npos) << part << " in " << e;
}

}  // namespace

TEST(BuildProblemErrors, TheArmProblemItselfBuilds) { EXPECT_EQ(buildError(armProblem()), ""); }

TEST(BuildProblemErrors, AnUnknownStartJointIsNamed) {
  expectMessage(buildError(armProblem({{"elbow: 0}", "wrist: 0}"}})),
                "arm.yaml: start.joints: ", {"unknown joint 'wrist'"});
}

TEST(BuildProblemErrors, AnUnknownJointOfALevelIsNamed) {
  expectMessage(
      buildError(armProblem({{"world:", "levels: [{joints: [shoulder, wrist]}, full]\nworld:"}})),
      "arm.yaml: levels[0]: ", {"no joint named 'wrist'"});
}

TEST(BuildProblemErrors, AGoalJointOutsideItsLimitsNamesTheJointAndTheLimits) {
  expectMessage(buildError(armProblem({{"elbow: 0.5", "elbow: -3.5"}})),
                "arm.yaml: goal.joints: ", {"joint 'elbow' = -3.5 is outside its limits [-3, 3]"});
}

TEST(BuildProblemErrors, AFloatingBaseOutsideTheBoundsNamesTheAxisAndTheBounds) {
  const std::string text = "robot: {urdf: " + kErrorData +
                           "arm.urdf, base: floating, bounds: {min: [-3, -3, -3], max: [3, 3, "
                           "3]}}\nstart: {base: {xyz: [0, 0, 2]}}\n"
                           "goal: {base: {xyz: [1, 0, 5]}}\n";
  expectMessage(buildError(text), "arm.yaml: goal.base: ",
                {"z = 5 is outside the base bounds [-3, 3] (robot.bounds)"});
}

TEST(BuildProblemErrors, AStartInCollisionNamesTheLinkAndTheObstacle) {
  expectMessage(buildError(armProblem({{"shoulder: 0,", "shoulder: 1.5707963,"}})),
                "arm.yaml: start: ", {"in collision: link 'lower' touches obstacle 'post'"});
}

TEST(BuildProblemErrors, AGoalInSelfCollisionNamesBothLinks) {
  expectMessage(buildError(armProblem({{"elbow: 0.5", "elbow: 3"}})),
                "arm.yaml: goal: ", {"in collision: link 'base' touches link 'lower'"});
}

TEST(BuildProblemErrors, AMalformedUrdfNamesTheFieldTheUrdfAndItsLine) {
  expectMessage(buildError(armProblem({{"arm.urdf", "malformed.urdf"}})), "arm.yaml: robot.urdf: ",
                {kErrorData + "malformed.urdf (line 3)", "malformed XML"});
}

TEST(BuildProblemErrors, AMalformedWorldUrdfNamesItsField) {
  expectMessage(
      buildError(armProblem({{"world:", "world_urdf: " + kErrorData + "malformed.urdf\nworld:"}})),
      "arm.yaml: world_urdf: ", {kErrorData + "malformed.urdf", "malformed XML"});
}

TEST(BuildProblemErrors, AMalformedWorldMeshNamesTheFieldTheObstacleAndTheMesh) {
  expectMessage(buildError(armProblem({{"{name: post, box: [0.2, 0.2, 1]",
                                        "{name: shelf, mesh: " + kErrorData + "malformed.stl"}})),
                "arm.yaml: world[0].mesh: ",
                {"obstacle 'shelf'", kErrorData + "malformed.stl", "cannot be read"});
}

TEST(BuildProblemErrors, AWorldMeshWithoutTrianglesSaysSo) {
  expectMessage(
      buildError(armProblem({{"{name: post, box: [0.2, 0.2, 1]",
                              "{name: shelf, mesh: " + kErrorData + "no_facets.stl"}})),
      "arm.yaml: world[0].mesh: ",
      {"obstacle 'shelf'", kErrorData + "no_facets.stl", "the file contains no triangles"});
}

TEST(BuildProblemErrors, ADegenerateWorldMeshSaysSo) {
  expectMessage(buildError(armProblem({{"{name: post, box: [0.2, 0.2, 1]",
                                        "{name: shelf, mesh: " + kErrorData + "degenerate.obj"}})),
                "arm.yaml: world[0].mesh: ",
                {"obstacle 'shelf'", kErrorData + "degenerate.obj", "the mesh is degenerate"});
}

TEST(BuildProblemErrors, ADegenerateRobotMeshNamesTheUrdfAndTheLink) {
  const std::string text = "robot: {urdf: " + kErrorData +
                           "degenerate_link.urdf}\nstart: {joints: {j: 0}}\n"
                           "goal: {joints: {j: 1}}\n";
  expectMessage(buildError(text), "arm.yaml: robot.urdf: ",
                {kErrorData + "degenerate_link.urdf", "link 'base'", "the mesh is degenerate"});
}

TEST(BuildProblemErrors, AnSrdfThatNamesAnUnknownLinkIsNamed) {
  expectMessage(
      buildError(armProblem({{"arm.urdf}", "arm.urdf, srdf: " + kErrorData + "ghost.srdf}"}})),
      "arm.yaml: robot.srdf: ", {kErrorData + "ghost.srdf", "link 'ghost'"});
}

TEST(BuildProblemErrors, ASphereOnAnUnknownOrNonRootLinkIsNamed) {
  const std::string floating = "robot: {urdf: " + kErrorData +
                               "arm.urdf, base: floating, bounds: {min: [-3, -3, -3], max: [3, "
                               "3, 3]}}\nlevels: [{sphere: {radius: 0.05, link: LINK}}, full]\n"
                               "start: {base: {xyz: [0, 0, 2]}}\ngoal: {base: {xyz: [1, 0, 2]}}\n";
  auto withLink = [&](const std::string& link) {
    std::string text = floating;
    text.replace(text.find("LINK"), 4, link);
    return text;
  };
  expectMessage(buildError(withLink("nolink")),
                "arm.yaml: levels[0].sphere.link: ", {"unknown link 'nolink'"});
  expectMessage(buildError(withLink("lower")),
                "arm.yaml: levels[0].sphere.link: ", {"on the root link 'base'"});
  EXPECT_EQ(buildError(withLink("base")), "");
}

TEST(BuildProblemErrors, ALevelWhoseDeclaredSpaceIsNotItsRobotsIsRejected) {
  expectMessage(buildError(armProblem({{"world:", "levels:\n  - {urdf: " + kErrorData +
                                                      "arm.urdf, space: SE3}\n  - full\nworld:"}})),
                "arm.yaml: levels[0].space: ",
                {"declares SE3 (dimension 6), but the level's robot moves in R2 (dimension 2)"});
}

TEST(BuildProblem, JointsZeroIsTheBaseAloneOfAFloatingRobot) {
  const std::string snake = std::string(QMP_SOURCE_DIR) + "/benchmarks/snake/snake.yaml";
  Variant v(snake, "  - urdf: snake_head.urdf\n    space: SE3\n", "  - joints: 0\n", "base-alone");
  const auto p = loadProblemFile(v.path());
  ASSERT_EQ(p.levels.size(), 3u);
  EXPECT_EQ(spaceOf(p, 0), "R3");
  EXPECT_EQ(spaceOf(p, 1), "SE3");
  EXPECT_EQ(p.levels[2].si->getStateSpace()->getDimension(), 10u);
  EXPECT_EQ(p.levels[1].kind, qmp::problem::Level::Kind::Subset);
}

TEST(BuildProblem, JointsZeroOfAFixedBaseRobotIsAnErrorNamingTheField) {
  const std::string kuka = std::string(QMP_SOURCE_DIR) + "/benchmarks/kuka/kuka_primitive.yaml";
  Variant v(kuka, "  - joints: 5\n", "  - joints: 0\n", "zero-joints");
  const std::string e = errorOf(v.path());
  EXPECT_NE(e.find("levels[0].joints"), std::string::npos) << e;
  EXPECT_NE(e.find("base alone"), std::string::npos) << e;
}
