#include "qmp/collision/geometry.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "qmp/error.h"

namespace {

using namespace qmp::collision;
using qmp::collision::test::at;
using qmp::collision::test::dataPath;

Eigen::Isometry3d turned(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  pose.translation() = t;
  return pose;
}

bool contains(const Aabb& box, const Eigen::Vector3d& p) {
  return (p.array() >= box.lower.array() - 1e-12).all() &&
         (p.array() <= box.upper.array() + 1e-12).all();
}

// Appends `box` (centre, full sides) to `mesh` as 12 outward triangles.
void appendBox(TriangleMesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& sides) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.push_back(centre + 0.5 * Eigen::Vector3d((i & 1) ? sides.x() : -sides.x(),
                                                           (i & 2) ? sides.y() : -sides.y(),
                                                           (i & 4) ? sides.z() : -sides.z()));
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
  for (const auto& q : quads) {
    mesh.triangles.emplace_back(base + q[0], base + q[1], base + q[2]);
    mesh.triangles.emplace_back(base + q[0], base + q[2], base + q[3]);
  }
}

TEST(WorldAabb, ContainsEveryCornerOfARotatedBox) {
  const Shape box = makeBox({1.0, 2.0, 0.5});
  const Eigen::Isometry3d pose = turned({1, 2, 3}, 0.7, {0.3, -1.0, 2.0});
  const Aabb aabb = worldAabb(box, pose);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c(i & 1 ? 0.5 : -0.5, i & 2 ? 1.0 : -1.0, i & 4 ? 0.25 : -0.25);
    EXPECT_TRUE(contains(aabb, pose * c));
  }
}

TEST(WorldAabb, OfAMeshIsItsVertexBoundsWhenNotRotated) {
  auto mesh = std::make_shared<TriangleMesh>(loadMesh(dataPath("box_quads.obj")));
  const Aabb aabb = worldAabb(makeMesh(mesh), at(1, 0, 0));
  EXPECT_TRUE(aabb.lower.isApprox(Eigen::Vector3d(10.5, -1.0, -1.5)));
  EXPECT_TRUE(aabb.upper.isApprox(Eigen::Vector3d(11.5, 1.0, 1.5)));
}

TEST(Intersects, SeparatesBoxesOnlyByTheirGap) {
  const Shape a = makeBox({1, 1, 1});
  EXPECT_TRUE(intersects(a, at(0, 0, 0), a, at(0.99, 0, 0)));
  EXPECT_FALSE(intersects(a, at(0, 0, 0), a, at(1.01, 0, 0)));
  const Shape ball = makeSphere(0.5);
  const Shape rod = makeCylinder(0.1, 2.0);
  EXPECT_TRUE(intersects(ball, at(0, 0, 0), rod, at(0.55, 0, 0)));
  EXPECT_FALSE(intersects(ball, at(0, 0, 0), rod, at(0.65, 0, 0)));
}

TEST(Intersects, FindsAPrimitiveInsideAMeshAndAMeshAgainstAMesh) {
  auto cube = std::make_shared<TriangleMesh>(loadMesh(dataPath("cube.stl")));
  const Shape mesh = makeMesh(cube);
  const Shape ball = makeSphere(0.1);
  EXPECT_TRUE(intersects(mesh, at(0, 0, 0), ball, at(0.55, 0, 0)));
  EXPECT_FALSE(intersects(mesh, at(0, 0, 0), ball, at(0.65, 0, 0)));
  EXPECT_TRUE(intersects(mesh, at(0, 0, 0), mesh, at(0.9, 0.9, 0)));
  EXPECT_FALSE(intersects(mesh, at(0, 0, 0), mesh, at(1.1, 0, 0)));
}

TEST(MaxDistance, IsExactForABoxCornerAndBoundsEveryPointOfEachShape) {
  const Shape box = makeBox({2.0, 2.0, 2.0});
  EXPECT_NEAR(maxDistanceToPoint(box, at(1, 0, 0), Eigen::Vector3d::Zero()), std::sqrt(4 + 1 + 1),
              1e-12);
  EXPECT_NEAR(
      maxDistanceToLine(box, at(1, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()),
      std::sqrt(4 + 1), 1e-12);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Shape shapes[] = {makeBox({0.3, 0.5, 0.7}), makeSphere(0.4), makeCylinder(0.2, 0.9)};
  const Eigen::Isometry3d pose = turned({0, 1, 1}, 1.1, {0.5, 0.2, -0.3});
  const Eigen::Vector3d point(0.1, 0.2, 0.3);
  const Eigen::Vector3d dir = Eigen::Vector3d(1, -1, 2).normalized();
  for (const Shape& s : shapes) {
    const double toPoint = maxDistanceToPoint(s, pose, point);
    const double toLine = maxDistanceToLine(s, pose, point, dir);
    for (int k = 0; k < 2000; ++k) {
      // A random point inside the shape's local box, kept if inside the shape.
      const Eigen::Vector3d local =
          Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(s.localHalfExtent);
      const bool inside =
          s.kind == qmp::robot::Geometry::Kind::Box ||
          (s.kind == qmp::robot::Geometry::Kind::Sphere && local.norm() <= s.size[0]) ||
          (s.kind == qmp::robot::Geometry::Kind::Cylinder && local.head<2>().norm() <= s.size[0]);
      if (!inside) continue;
      const Eigen::Vector3d x = pose * local;
      const Eigen::Vector3d v = x - point;
      EXPECT_LE(v.norm(), toPoint + 1e-12);
      EXPECT_LE((v - v.dot(dir) * dir).norm(), toLine + 1e-12);
    }
  }
}

TEST(Thinnest, IsTheSmallestBoxSideTheDiameterOrTheShorterCylinderExtent) {
  EXPECT_DOUBLE_EQ(makeBox({0.3, 0.05, 2.0}).thinnest, 0.05);
  EXPECT_DOUBLE_EQ(makeSphere(0.2).thinnest, 0.4);
  EXPECT_DOUBLE_EQ(makeCylinder(0.2, 0.1).thinnest, 0.1);
  EXPECT_DOUBLE_EQ(makeCylinder(0.2, 1.0).thinnest, 0.4);
}

TEST(Thinnest, OfABoxMeshIsItsSmallestSide) {
  auto box = std::make_shared<TriangleMesh>(loadMesh(dataPath("box_quads.obj")));
  EXPECT_NEAR(makeMesh(box).thinnest, 1.0, 1e-6);
}

TEST(Thinnest, OfATShapedMeshFindsTheThinPlateThatTheBoundingBoxMisses) {
  // A 1 m base block with a 2 cm plate standing on it: every OBB of the
  // whole is at least 0.5 m thick, but the plate is 2 cm.
  auto t = std::make_shared<TriangleMesh>();
  appendBox(*t, {0, 0, 0}, {1.0, 1.0, 0.5});
  appendBox(*t, {0, 0, 0.75}, {1.0, 0.02, 1.0});
  EXPECT_NEAR(makeMesh(t).thinnest, 0.02, 1e-9);
}

TEST(Thinnest, OfAFlatMeshIsZero) {
  auto flat = std::make_shared<TriangleMesh>(loadMesh(dataPath("cube.stl"), {1.0, 1.0, 0.0}));
  EXPECT_EQ(makeMesh(flat).thinnest, 0.0);
}

TEST(ShapeFactory, BuildsOneBvhPerMeshFileAndScale) {
  ShapeFactory factory;
  const auto g =
      qmp::collision::test::mesh(dataPath("cube.stl"), Eigen::Vector3d::Ones(), at(0, 0, 0));
  auto g2 = g;
  g2.scale = Eigen::Vector3d::Constant(2.0);
  const Shape a = factory.make(g, "link 'a'");
  const Shape b = factory.make(g, "link 'b'");
  const Shape c = factory.make(g2, "link 'c'");
  EXPECT_EQ(a.geometry.get(), b.geometry.get());
  EXPECT_NE(a.geometry.get(), c.geometry.get());
  EXPECT_EQ(factory.meshes().size(), 2u);
}

TEST(ShapeFactory, RejectsANonPositiveSizeNamingTheOwner) {
  ShapeFactory factory;
  try {
    factory.make(qmp::collision::test::box({1.0, 0.0, 1.0}, at(0, 0, 0)), "link 'bad'");
    FAIL() << "no InputError";
  } catch (const qmp::InputError& e) {
    EXPECT_STREQ(e.what(), "link 'bad': box size y must be a positive number");
  }
}

TEST(ShapeFactory, PrefixesMeshErrorsWithTheOwner) {
  ShapeFactory factory;
  try {
    factory.make(qmp::collision::test::mesh(dataPath("missing.stl"), {1, 1, 1}, at(0, 0, 0)),
                 "obstacle 'shelf'");
    FAIL() << "no InputError";
  } catch (const qmp::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("obstacle 'shelf': mesh '", 0), 0u) << e.what();
  }
}

}  // namespace
