#include "qmp/collision/world.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "qmp/collision/robot_checker.h"
#include "qmp/error.h"

namespace {

using namespace qmp::collision;
using qmp::collision::test::at;
using qmp::collision::test::dataPath;
using qmp::collision::test::ModelBuilder;

// A robot that is one 0.2 m box on a floating base.
std::shared_ptr<const qmp::robot::Model> boxRobot() {
  ModelBuilder b("box", {qmp::collision::test::box({0.2, 0.2, 0.2}, at(0, 0, 0))});
  return b.build();
}

// A robot that is one ball of radius 0.1 m, to probe where obstacles are.
// Mesh obstacles are surfaces, so the probe must cross one to touch it.
std::shared_ptr<const qmp::robot::Model> probe() {
  ModelBuilder b("probe", {qmp::collision::test::sphere(0.1, at(0, 0, 0))});
  return b.build();
}

TEST(World, ABoxLinkIsFreeBesideABoxObstacleAndCollidesWhenItOverlaps) {
  auto world = World::Builder().addBox("table", {1.0, 1.0, 0.1}, at(0, 0, 0)).build();
  const RobotCollisionChecker checker(boxRobot(), world);
  EXPECT_TRUE(checker.isFree(at(0, 0, 0.16), nullptr));
  EXPECT_FALSE(checker.isFree(at(0, 0, 0.14), nullptr));
  EXPECT_TRUE(checker.isFree(at(0.61, 0, 0), nullptr));
  EXPECT_FALSE(checker.isFree(at(0.59, 0, 0), nullptr));
}

TEST(World, PlacesAnStlObstacleByItsPoseAndScale) {
  auto world =
      World::Builder().addMesh("crate", dataPath("cube.stl"), {2.0, 1.0, 1.0}, at(5, 0, 0)).build();
  const RobotCollisionChecker checker(probe(), world);
  EXPECT_FALSE(checker.isFree(at(5.95, 0, 0), nullptr));
  EXPECT_TRUE(checker.isFree(at(6.15, 0, 0), nullptr));
  EXPECT_FALSE(checker.isFree(at(5, 0.45, 0), nullptr));
  EXPECT_TRUE(checker.isFree(at(5, 0.65, 0), nullptr));
}

TEST(World, PlacesAnObjObstacleWhereItsVerticesSay) {
  auto world =
      World::Builder().addMesh("box", dataPath("box_quads.obj"), {1, 1, 1}, at(0, 0, 0)).build();
  const RobotCollisionChecker checker(probe(), world);
  EXPECT_FALSE(checker.isFree(at(10, 0.95, 1.45), nullptr));
  EXPECT_TRUE(checker.isFree(at(10, 1.15, 0), nullptr));
  EXPECT_TRUE(checker.isFree(at(0, 0, 0), nullptr));
}

TEST(World, PlacesAColladaCubeByItsNodeTransforms) {
  auto world = World::Builder()
                   .addMesh("cube", dataPath("cube_node_transform.dae"), {1, 1, 1}, at(0, 0, 0))
                   .build();
  const RobotCollisionChecker checker(probe(), world);
  EXPECT_FALSE(checker.isFree(at(2, 0, 1.2), nullptr));  // inside the 0.5 m cube at (2, 0, 1)
  EXPECT_TRUE(checker.isFree(at(0, 0, 0), nullptr));     // no node transform
  EXPECT_TRUE(checker.isFree(at(2, 0, 0), nullptr));     // outer node only
  EXPECT_TRUE(checker.isFree(at(2, 1, 0), nullptr));     // rotated Z_UP -> Y_UP
}

TEST(World, SeesAMeshObstacleAsItsSurfaceSoAPartWhollyInsideIsNotSeen) {
  auto world =
      World::Builder().addMesh("crate", dataPath("cube.stl"), {4.0, 4.0, 4.0}, at(0, 0, 0)).build();
  const RobotCollisionChecker checker(probe(), world);
  EXPECT_TRUE(checker.isFree(at(0, 0, 0), nullptr));
  EXPECT_FALSE(checker.isFree(at(1.95, 0, 0), nullptr));
}

TEST(World, ComposesTheObstaclePoseWithTheGeometryOrigin) {
  auto g = qmp::collision::test::box({0.5, 0.5, 0.5}, at(0, 0, 1));
  auto world = World::Builder().add("raised", g, at(3, 0, 0)).build();
  const RobotCollisionChecker checker(probe(), world);
  EXPECT_FALSE(checker.isFree(at(3, 0, 1), nullptr));
  EXPECT_TRUE(checker.isFree(at(3, 0, 0), nullptr));
}

TEST(World, ReportsTheObstacleThatAShapeTouches) {
  auto world = World::Builder()
                   .addBox("left", {1, 1, 1}, at(-2, 0, 0))
                   .addSphere("right", 0.5, at(2, 0, 0))
                   .addCylinder("pole", 0.1, 3.0, at(0, 2, 0))
                   .build();
  const Shape ball = makeSphere(0.2);
  EXPECT_EQ(world->firstContact(ball, at(1.4, 0, 0)), world->find("right"));
  EXPECT_EQ(world->firstContact(ball, at(-1.4, 0, 0)), world->find("left"));
  EXPECT_EQ(world->firstContact(ball, at(0, 2, 1.55)), world->find("pole"));
  EXPECT_EQ(world->firstContact(ball, at(0, 0, 0)), -1);
  EXPECT_EQ(world->find("nothing"), -1);
}

TEST(World, RejectsAnObstacleNameUsedTwice) {
  World::Builder builder;
  builder.addBox("wall", {1, 1, 1}, at(0, 0, 0));
  try {
    builder.addSphere("wall", 1.0, at(3, 0, 0));
    FAIL() << "no InputError";
  } catch (const qmp::InputError& e) {
    EXPECT_STREQ(e.what(), "obstacle 'wall': the name is used twice");
  }
}

TEST(World, NamesTheObstacleWhoseMeshCannotBeLoaded) {
  try {
    World::Builder().addMesh("shelf", dataPath("degenerate.obj"), {1, 1, 1}, at(0, 0, 0));
    FAIL() << "no InputError";
  } catch (const qmp::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("obstacle 'shelf': mesh '", 0), 0u) << message;
    EXPECT_NE(message.find("degenerate.obj"), std::string::npos) << message;
  }
}

TEST(World, ThinnestPartIsTheThinnestObstacle) {
  auto world = World::Builder()
                   .addBox("plate", {1.0, 1.0, 0.03}, at(0, 0, 0))
                   .addSphere("ball", 0.5, at(2, 0, 0))
                   .build();
  EXPECT_DOUBLE_EQ(world->thinnestPart(), 0.03);
  EXPECT_TRUE(std::isinf(World().thinnestPart()));
}

}  // namespace
