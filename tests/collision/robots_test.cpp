// The collision layer on the real robots of shared/assets (Panda, KUKA LWR,
// Baxter), loaded by the robot layer from their URDFs and SRDFs.
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "qmp/collision/robot_checker.h"
#include "qmp/collision/robot_displacement.h"
#include "qmp/robot/srdf.h"
#include "qmp/robot/subset.h"
#include "qmp/robot/urdf.h"

namespace {

using namespace qmp::collision;
using qmp::robot::PackagePath;

std::string asset(const std::string& relative) {
  return std::string(QMP_SHARED_DIR) + "/assets/" + relative;
}

#define QMP_REQUIRE_ASSETS()                             \
  do {                                                   \
    std::error_code ec;                                  \
    if (!std::filesystem::is_directory(asset(""), ec)) { \
      GTEST_SKIP() << "shared/assets is not available";  \
    }                                                    \
  } while (false)

struct Robot {
  std::shared_ptr<const qmp::robot::Model> model;
  std::shared_ptr<const RobotGeometry> geometry;  // built once, shared by the checkers
  RobotCollisionChecker::LinkPairs disabled;
};

Robot load(const std::string& urdf, const std::string& srdf, ShapeFactory* factory = nullptr) {
  Robot r;
  r.model =
      std::make_shared<const qmp::robot::Model>(qmp::robot::loadUrdf(asset(urdf), PackagePath{}));
  if (!srdf.empty()) r.disabled = qmp::robot::loadSrdf(asset(srdf), *r.model).disabledCollisions;
  r.geometry = factory ? std::make_shared<const RobotGeometry>(*r.model, *factory)
                       : std::make_shared<const RobotGeometry>(*r.model);
  return r;
}

std::string describeAll(const std::vector<Contact>& contacts) {
  std::string s;
  for (const Contact& c : contacts) s += describe(c) + "; ";
  return s;
}

// Checks that `q` is free of self-collision, listing the contacts if not.
void expectSelfCollisionFree(const Robot& r, const std::vector<double>& q) {
  const RobotCollisionChecker checker(r.model, r.geometry, std::make_shared<const World>(), {},
                                      r.disabled);
  ASSERT_EQ(q.size(), r.model->dofCount());
  EXPECT_TRUE(checker.isFree(Eigen::Isometry3d::Identity(), q.data()))
      << describeAll(checker.contacts(Eigen::Isometry3d::Identity(), q.data()));
  EXPECT_FALSE(checker.selfPairs().empty());
}

std::vector<double> zeros(const Robot& r) { return std::vector<double>(r.model->dofCount(), 0.0); }

std::size_t meshShapes(const RobotGeometry& g) {
  std::size_t n = 0;
  for (const LinkShape& s : g.shapes()) {
    if (s.shape.kind == qmp::robot::Geometry::Kind::Mesh) {
      EXPECT_FALSE(s.shape.mesh->triangles.empty());
      ++n;
    }
  }
  return n;
}

TEST(Panda, LoadsItsCollisionMeshesAndIsSelfCollisionFreeInTheSrdfsNamedStates) {
  QMP_REQUIRE_ASSETS();
  const Robot panda = load("panda/panda.urdf", "panda/panda.srdf");
  EXPECT_EQ(meshShapes(*panda.geometry), 11u);
  ASSERT_EQ(panda.model->dofCount(), 8u);  // 7 arm joints + 1 finger (the other mimics it)
  // group_state "ready" and "extended" of panda.srdf, fingers closed.
  expectSelfCollisionFree(panda, {0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0});
  expectSelfCollisionFree(panda, {0, 0, 0, 0, 0, 1.571, 0.785, 0});
}

TEST(Panda, AtZeroBendsItsWristBackSoTheHandTouchesLink5) {
  // q = 0 is not the Panda's home: joint 6 at 0 folds the hand 90 degrees
  // back onto the forearm, and the collision meshes overlap there (the SRDF
  // does not disable link5-link7 or link5-hand).
  QMP_REQUIRE_ASSETS();
  const Robot panda = load("panda/panda.urdf", "panda/panda.srdf");
  const RobotCollisionChecker checker(panda.model, panda.geometry, std::make_shared<const World>(),
                                      {}, panda.disabled);
  const auto contacts = checker.contacts(Eigen::Isometry3d::Identity(), zeros(panda).data());
  EXPECT_EQ(describeAll(contacts),
            "link 'panda_link5' touches link 'panda_link7'; "
            "link 'panda_link5' touches link 'panda_hand'; ");
}

TEST(KukaLwr, LoadsItsConvexHullsAndIsSelfCollisionFreeAtZeroWithTheWristPairDisabled) {
  QMP_REQUIRE_ASSETS();
  Robot kuka = load("kuka_lwr/kuka_lwr.urdf", "");
  EXPECT_EQ(meshShapes(*kuka.geometry), 8u);
  // There is no SRDF: the convex hulls of links 5 and 7 overlap across the
  // short link 6 at every wrist angle, so a user must disable that pair (as
  // MoveIt's setup assistant would, as "Always" in collision).
  const RobotCollisionChecker bare(kuka.model, kuka.geometry, std::make_shared<const World>());
  EXPECT_EQ(describeAll(bare.contacts(Eigen::Isometry3d::Identity(), zeros(kuka).data())),
            "link 'lwr_arm_5_link' touches link 'lwr_arm_7_link'; ");
  kuka.disabled = {{"lwr_arm_5_link", "lwr_arm_7_link"}};
  expectSelfCollisionFree(kuka, zeros(kuka));
}

TEST(KukaLwr, VisualColladaMeshesComeOutInMetresWithTheUrdfScale) {
  QMP_REQUIRE_ASSETS();
  // The file declares centimetres but stores metres; the URDF's scale 100
  // cancels the unit (see mesh.h).
  const TriangleMesh m =
      loadMesh(asset("kuka_lwr/meshes/arm_segment_a.dae"), Eigen::Vector3d::Constant(100.0));
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(1e9), upper = -lower;
  for (const Eigen::Vector3d& v : m.vertices) {
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
  const Eigen::Vector3d extent = upper - lower;
  EXPECT_GT(extent.maxCoeff(), 0.1);  // a 20 cm segment, not 2 mm or 20 m
  EXPECT_LT(extent.maxCoeff(), 0.5);
}

TEST(Baxter, LoadsEachColladaMeshOnceAndIsSelfCollisionFreeAtZeroWithTheSrdfPairsDisabled) {
  QMP_REQUIRE_ASSETS();
  ShapeFactory factory;
  const Robot baxter = load("baxter/baxter.urdf", "baxter/baxter.srdf", &factory);
  EXPECT_EQ(meshShapes(*baxter.geometry), 2u);  // torso and pedestal; the arms are cylinders
  EXPECT_EQ(factory.meshes().size(), 2u);
  expectSelfCollisionFree(baxter, zeros(baxter));
}

TEST(Panda, InTheReadyStateTouchesATableOnlyWithItsFingersWhenTheTableIsJustBelowThem) {
  QMP_REQUIRE_ASSETS();
  const Robot panda = load("panda/panda.urdf", "panda/panda.srdf");
  const std::vector<double> ready = {0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0};
  qmp::robot::Data data(*panda.model);
  qmp::robot::forwardKinematics(*panda.model, data, Eigen::Isometry3d::Identity(), ready.data());
  const Eigen::Isometry3d hand =
      data.linkPose[static_cast<std::size_t>(panda.model->linkIndex("panda_hand"))];
  ASSERT_LT(hand.linear().col(2).z(), -0.99);  // the hand points down
  // The fingertips end about 0.11 m below the hand frame.
  const auto tableAt = [&](double top) {
    return World::Builder()
        .addBox(
            "table", {0.3, 0.3, 0.05},
            qmp::collision::test::at(hand.translation().x(), hand.translation().y(), top - 0.025))
        .build();
  };
  const double z = hand.translation().z();
  const RobotCollisionChecker touching(panda.model, panda.geometry, tableAt(z - 0.1), {},
                                       panda.disabled);
  const RobotCollisionChecker clear(panda.model, panda.geometry, tableAt(z - 0.2), {},
                                    panda.disabled);
  EXPECT_EQ(describeAll(touching.contacts(Eigen::Isometry3d::Identity(), ready.data())),
            "link 'panda_leftfinger' touches obstacle 'table'; "
            "link 'panda_rightfinger' touches obstacle 'table'; ");
  EXPECT_TRUE(clear.isFree(Eigen::Isometry3d::Identity(), ready.data()));
}

TEST(Panda, DisplacementBoundHoldsForRandomMotionsOfTheRealArm) {
  QMP_REQUIRE_ASSETS();
  const Robot panda = load("panda/panda.urdf", "");
  const RobotGeometry& geometry = *panda.geometry;
  const RobotReach reach = computeReach(*panda.model, geometry);
  ASSERT_EQ(reach.dofReach.size(), panda.model->dofCount());
  std::mt19937 rng(3);
  qmp::robot::Data d1(*panda.model), d2(*panda.model);
  const std::size_t n = panda.model->dofCount();
  for (int pair = 0; pair < 50; ++pair) {
    std::vector<double> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& j = panda.model->joints[static_cast<std::size_t>(panda.model->dofJoints[i])];
      std::uniform_real_distribution<double> u(j.lower, j.upper);
      a[i] = u(rng);
      b[i] = u(rng);
    }
    const double bound = maxDisplacement(reach, Eigen::Isometry3d::Identity(), a.data(),
                                         Eigen::Isometry3d::Identity(), b.data());
    qmp::robot::forwardKinematics(*panda.model, d1, Eigen::Isometry3d::Identity(), a.data());
    qmp::robot::forwardKinematics(*panda.model, d2, Eigen::Isometry3d::Identity(), b.data());
    for (const LinkShape& s : geometry.shapes()) {
      if (!s.shape.mesh) continue;
      for (const Eigen::Vector3d& v : s.shape.mesh->vertices) {
        const Eigen::Vector3d p = s.origin * v;
        const double moved = (d2.linkPose[static_cast<std::size_t>(s.link)] * p -
                              d1.linkPose[static_cast<std::size_t>(s.link)] * p)
                                 .norm();
        ASSERT_LE(moved, bound + 1e-12);
      }
    }
  }
  // The thinnest part (finger pads) sets the default resolution: about 1-2 cm.
  const double thinnest = thinnestPart(geometry);
  EXPECT_GT(thinnest, 0.002);
  EXPECT_LT(thinnest, 0.05);
}

}  // namespace
