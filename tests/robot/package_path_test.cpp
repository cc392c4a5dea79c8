// package:// resolution through ROS_PACKAGE_PATH and explicit folders.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "qmp/error.h"
#include "qmp/robot/package_path.h"
#include "qmp/robot/urdf.h"
#include "robot_test_util.h"

namespace qmp::robot {
namespace {

namespace fs = std::filesystem;

/// Sets ROS_PACKAGE_PATH for one test and restores it afterwards.
class ScopedRosPackagePath {
 public:
  explicit ScopedRosPackagePath(const std::string& value) {
    if (const char* old = std::getenv("ROS_PACKAGE_PATH")) old_ = old;
    ::setenv("ROS_PACKAGE_PATH", value.c_str(), 1);
  }
  ~ScopedRosPackagePath() {
    if (old_) {
      ::setenv("ROS_PACKAGE_PATH", old_->c_str(), 1);
    } else {
      ::unsetenv("ROS_PACKAGE_PATH");
    }
  }

 private:
  std::optional<std::string> old_;
};

std::string normal(const fs::path& p) { return p.lexically_normal().string(); }

const char* kPackageXml =
    "<?xml version='1.0'?>\n<package format='2'>\n  <name> my_robot_description </name>\n"
    "  <version>1.0.0</version>\n</package>\n";

const char* kUrdf =
    "<robot name='r'><link name='body'><collision><geometry>"
    "<mesh filename='package://my_robot_description/meshes/part.stl' scale='0.001 0.001 0.001'/>"
    "</geometry></collision></link></robot>";

TEST(PackagePath, FromEnvironmentSplitsRosPackagePathAndSkipsEmptyEntries) {
  ScopedRosPackagePath env("/a::/b/c:");
  const PackagePath p = PackagePath::fromEnvironment();
  ASSERT_EQ(p.dirs.size(), 2u);
  EXPECT_EQ(p.dirs[0], "/a");
  EXPECT_EQ(p.dirs[1], "/b/c");
}

TEST(PackagePath, FindsAPackageByItsPackageXmlThroughRosPackagePath) {
  test::TempDir dir("pkg_xml");
  // The folder name differs from the package name, as in many checkouts.
  dir.write("ws/description_folder/package.xml", kPackageXml);
  const std::string mesh = dir.write("ws/description_folder/meshes/part.stl", "solid x\n");
  ScopedRosPackagePath env("/nonexistent/folder:" + (dir.path / "ws").string());
  const Model m = parseUrdfString(kUrdf, dir.path.string(), PackagePath::fromEnvironment());
  ASSERT_EQ(m.links[0].collision.size(), 1u);
  EXPECT_EQ(m.links[0].collision[0].meshPath, normal(mesh));
  EXPECT_TRUE(m.links[0].collision[0].scale.isApprox(Eigen::Vector3d::Constant(0.001)));
}

TEST(PackagePath, FindsAPackageAsASubFolderNamedLikeIt) {
  test::TempDir dir("pkg_sub");
  const std::string mesh = dir.write("ws/other_pkg/meshes/part.stl", "solid x\n");
  PackagePath p;
  p.add((dir.path / "ws").string());
  EXPECT_EQ(p.resolve("package://other_pkg/meshes/part.stl", "/"), normal(mesh));
}

TEST(PackagePath, AFolderOfThePathCanBeThePackageItself) {
  test::TempDir dir("pkg_self");
  const std::string mesh = dir.write("ws/other_pkg/meshes/part.stl", "solid x\n");
  PackagePath byName;
  byName.add((dir.path / "ws/other_pkg").string());
  EXPECT_EQ(byName.resolve("package://other_pkg/meshes/part.stl", "/"), normal(mesh));

  dir.write("ws/renamed/package.xml", kPackageXml);
  const std::string mesh2 = dir.write("ws/renamed/meshes/part.stl", "solid x\n");
  PackagePath byXml;
  byXml.add((dir.path / "ws/renamed").string());
  EXPECT_EQ(byXml.resolve("package://my_robot_description/meshes/part.stl", "/"), normal(mesh2));
}

TEST(PackagePath, AnUnknownPackageNamesThePackageAndTheFoldersSearched) {
  test::TempDir dir("pkg_missing");
  fs::create_directories(dir.path / "one");
  fs::create_directories(dir.path / "two");
  PackagePath p;
  p.add((dir.path / "one").string());
  p.add((dir.path / "two").string());
  try {
    p.resolve("package://nope_pkg/meshes/x.stl", "/");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'nope_pkg'"), std::string::npos) << msg;
    EXPECT_NE(msg.find((dir.path / "one").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find((dir.path / "two").string()), std::string::npos) << msg;
  }
}

TEST(PackagePath, AnUnknownPackageInAUrdfAlsoNamesTheUrdfAndTheLink) {
  ScopedRosPackagePath env("/nonexistent/folder");
  try {
    parseUrdfString(kUrdf, "/", PackagePath::fromEnvironment(), BaseType::Fixed, "r.urdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("r.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'body'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'my_robot_description'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/nonexistent/folder"), std::string::npos) << msg;
  }
}

TEST(PackagePath, ResolvesFileUrisAbsoluteAndRelativePaths) {
  const PackagePath p;
  EXPECT_EQ(p.resolve("file:///opt/robot/m.stl", "/base"), "/opt/robot/m.stl");
  EXPECT_EQ(p.resolve("file://meshes/m.stl", "/base"), "/base/meshes/m.stl");
  EXPECT_EQ(p.resolve("/opt/robot/./m.stl", "/base"), "/opt/robot/m.stl");
  EXPECT_EQ(p.resolve("../meshes/m.stl", "/base/urdf"), "/base/meshes/m.stl");
  EXPECT_THROW(p.resolve("http://example.com/m.stl", "/base"), InputError);
  EXPECT_THROW(p.resolve("package:///m.stl", "/base"), InputError);
}

TEST(PackagePath, ResolvesTheRealPandaPackageNameInTheSharedAssets) {
  if (!test::haveAssets()) GTEST_SKIP() << "no shared assets at " << test::assetsDir();
  PackagePath p;
  p.add(test::assetsDir());
  const std::string got =
      p.resolve("package://moveit_resources_panda_description/meshes/collision/link0.stl", "/");
  EXPECT_EQ(got, normal(test::assetsDir() + "/panda/meshes/collision/link0.stl"));
  EXPECT_TRUE(fs::exists(got));
}

}  // namespace
}  // namespace qmp::robot
