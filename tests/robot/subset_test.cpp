// Subsets of a robot for nested robots, and the displacement bound.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmp/error.h"
#include "qmp/robot/subset.h"
#include "qmp/robot/urdf.h"
#include "robot_test_util.h"

namespace qmp::robot {
namespace {

using test::assetsDir;

Model panda() { return loadUrdf(assetsDir() + "/panda/panda.urdf", PackagePath{}); }

// 2R arm (lengths 1 and 0.5) followed by a prismatic slider along x (travel
// up to 0.2) carrying `tool`.
const char* kArm = R"(<robot name="arm">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="tip"/><link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="fix" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0.5 0 0"/></joint>
  <joint name="slide" type="prismatic"><parent link="tip"/><child link="tool"/>
    <axis xyz="1 0 0"/><limit lower="-0.1" upper="0.2" effort="1" velocity="1"/></joint>
</robot>)";

Model arm() { return parseUrdfString(kArm, ".", PackagePath{}, BaseType::Fixed, "arm.urdf"); }

TEST(Subset, JointsOfAChainRunFromTheBaseToTheTip) {
  const Model m = arm();
  const std::vector<int> chain = jointsOfChain(m, "tip");
  ASSERT_EQ(chain.size(), 3u);
  EXPECT_EQ(m.joints[chain[0]].name, "j1");
  EXPECT_EQ(m.joints[chain[2]].name, "fix");
  EXPECT_EQ(dofsOf(m, chain), (std::vector<int>{0, 1}));
  const std::vector<int> sub = jointsOfChain(m, "l1", "tool");
  EXPECT_EQ(dofsOf(m, sub), (std::vector<int>{1, 2}));
  EXPECT_THROW(jointsOfChain(m, "tool", "l1"), InputError);
  EXPECT_THROW(jointsOfChain(m, "wheel"), InputError);
}

TEST(Subset, NamedJointsGiveTheirDofsAndBadNamesAreInputErrors) {
  const Model m = arm();
  EXPECT_EQ(dofsOfJoints(m, {"slide", "j1"}), (std::vector<int>{2, 0}));
  auto message = [&m](const std::vector<std::string>& names) {
    try {
      dofsOfJoints(m, names);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "expected an InputError";
    return std::string();
  };
  const std::string unknown = message({"j1", "wrist"});
  EXPECT_NE(unknown.find("arm.urdf"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("'wrist'"), std::string::npos) << unknown;
  EXPECT_NE(message({"fix"}).find("fixed"), std::string::npos);
  EXPECT_NE(message({"j2", "j2"}).find("twice"), std::string::npos);
}

TEST(Subset, FirstDofsFollowTheKinematicOrder) {
  const Model m = arm();
  EXPECT_EQ(firstDofs(m, 2), (std::vector<int>{0, 1}));
  EXPECT_TRUE(firstDofs(m, 0).empty());
  EXPECT_THROW(firstDofs(m, 4), InputError);
  EXPECT_THROW(firstDofs(m, -1), InputError);
}

TEST(Subset, ALinkIsKeptIffEveryMovableJointAboveItIsInTheSet) {
  const Model m = arm();
  const auto keep = linksDependingOnlyOn(m, {0, 1});
  EXPECT_TRUE(keep[m.linkIndex("base")]);
  EXPECT_TRUE(keep[m.linkIndex("l2")]);
  EXPECT_TRUE(keep[m.linkIndex("tip")]) << "fixed joints do not exclude a link";
  EXPECT_FALSE(keep[m.linkIndex("tool")]);
  const auto onlySecond = linksDependingOnlyOn(m, {1});
  EXPECT_TRUE(onlySecond[m.linkIndex("base")]);
  EXPECT_FALSE(onlySecond[m.linkIndex("l1")]);
  EXPECT_FALSE(onlySecond[m.linkIndex("tip")]) << "j1 is above tip and not in the set";
}

TEST(Subset, PandaFingersNeedTheFingerDofAndTheMimicFingerCountsAsItsMaster) {
  SKIP_WITHOUT_ASSETS();
  const Model m = panda();
  const auto arm3 = linksDependingOnlyOn(m, firstDofs(m, 3));
  EXPECT_TRUE(arm3[m.linkIndex("panda_link3")]);
  EXPECT_FALSE(arm3[m.linkIndex("panda_link4")]);
  const auto arm7 = linksDependingOnlyOn(m, firstDofs(m, 7));
  EXPECT_TRUE(arm7[m.linkIndex("panda_hand")]);
  EXPECT_FALSE(arm7[m.linkIndex("panda_leftfinger")]);
  EXPECT_FALSE(arm7[m.linkIndex("panda_rightfinger")]);
  const auto all = linksDependingOnlyOn(m, firstDofs(m, 8));
  EXPECT_TRUE(all[m.linkIndex("panda_rightfinger")]);
}

TEST(JointReach, OfThePlanarArmIsTheLongestLeverBelowEachJoint) {
  const Model m = arm();
  std::vector<double> radius(m.links.size(), 0.0);
  std::vector<double> r = jointReach(m, radius);
  ASSERT_EQ(r.size(), 3u);
  // tool is at most 1 + 0.5 + 0.2 from j1's axis and 0.5 + 0.2 from j2's.
  EXPECT_DOUBLE_EQ(r[0], 1.7);
  EXPECT_DOUBLE_EQ(r[1], 0.7);
  EXPECT_DOUBLE_EQ(r[2], 1.0);
  EXPECT_DOUBLE_EQ(rootReach(m, radius), 1.7);

  radius[m.linkIndex("tool")] = 0.05;
  r = jointReach(m, radius);
  EXPECT_DOUBLE_EQ(r[0], 1.75);
  EXPECT_DOUBLE_EQ(r[1], 0.75);

  // Leaving out the tool (a nested robot of j1, j2) shortens the levers.
  radius[m.linkIndex("tool")] = -1.0;
  r = jointReach(m, radius);
  EXPECT_DOUBLE_EQ(r[0], 1.5);
  EXPECT_DOUBLE_EQ(r[1], 0.5);
  EXPECT_DOUBLE_EQ(r[2], 0.0);
  EXPECT_THROW(jointReach(m, std::vector<double>(2, 0.0)), std::invalid_argument);
}

TEST(JointReach, BoundsHowFarEveryPandaLinkMovesBetweenRandomConfigurations) {
  SKIP_WITHOUT_ASSETS();
  const Model m = panda();
  const double radius = 0.1;  // a ball of this radius around each link origin
  const std::vector<double> r = jointReach(m, std::vector<double>(m.links.size(), radius));
  ASSERT_EQ(r.size(), m.dofCount());
  EXPECT_DOUBLE_EQ(r[7], 1.0) << "the finger dof slides both fingers, on separate branches";

  std::mt19937 rng(7);
  Data a(m), b(m);
  const Eigen::Vector3d offsets[] = {{radius, 0, 0}, {0, -radius, 0}, {0, 0, radius}};
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> q1(m.dofCount()), q2(m.dofCount());
    for (std::size_t d = 0; d < m.dofCount(); ++d) {
      const Joint& j = m.joints[m.dofJoints[d]];
      std::uniform_real_distribution<double> u(j.lower, j.upper);
      q1[d] = u(rng);
      q2[d] = u(rng);
    }
    double bound = 0.0;
    for (std::size_t d = 0; d < m.dofCount(); ++d) bound += std::abs(q2[d] - q1[d]) * r[d];
    forwardKinematics(m, a, Eigen::Isometry3d::Identity(), q1.data());
    forwardKinematics(m, b, Eigen::Isometry3d::Identity(), q2.data());
    for (std::size_t l = 0; l < m.links.size(); ++l) {
      for (const Eigen::Vector3d& p : offsets) {
        const double moved = (b.linkPose[l] * p - a.linkPose[l] * p).norm();
        ASSERT_LE(moved, bound + 1e-12) << m.links[l].name << " trial " << trial;
      }
    }
  }
}

TEST(JointReach, RootReachBoundsEveryPointOfThePanda) {
  SKIP_WITHOUT_ASSETS();
  const Model m = panda();
  const double reach = rootReach(m, std::vector<double>(m.links.size(), 0.0));
  Data d(m);
  std::mt19937 rng(11);
  double farthest = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> q(m.dofCount());
    for (std::size_t k = 0; k < m.dofCount(); ++k) {
      const Joint& j = m.joints[m.dofJoints[k]];
      q[k] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    forwardKinematics(m, d, Eigen::Isometry3d::Identity(), q.data());
    for (const auto& pose : d.linkPose) farthest = std::max(farthest, pose.translation().norm());
  }
  EXPECT_LE(farthest, reach);
  EXPECT_GT(farthest, 0.5 * reach) << "the bound should not be wildly loose";
}

}  // namespace
}  // namespace qmp::robot
