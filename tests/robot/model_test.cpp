// Forward kinematics on small hand-written URDFs, against hand-computed values.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmp/error.h"
#include "qmp/robot/model.h"
#include "qmp/robot/urdf.h"

namespace qmp::robot {
namespace {

constexpr double kTol = 1e-12;

// A planar 2R arm in the xy plane: link1 is 1 long, link2 0.5, and `tip`
// sits at the end of link2.
const char* kPlanar2R = R"(<?xml version="1.0"?>
<robot name="planar2r">
  <link name="base"/>
  <link name="link1">
    <collision>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <geometry><box size="1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <collision>
      <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.5"/></geometry>
    </collision>
    <visual>
      <geometry><sphere radius="0.07"/></geometry>
    </visual>
  </link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 0 2"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.5 0 0"/>
  </joint>
</robot>)";

Model planar2R() { return parseUrdfString(kPlanar2R, ".", PackagePath{}); }

TEST(PlanarArm, LoadsTwoDofsInChainOrderWithLimits) {
  const Model m = planar2R();
  EXPECT_EQ(m.name, "planar2r");
  ASSERT_EQ(m.dofCount(), 2u);
  ASSERT_EQ(m.links.size(), 4u);
  EXPECT_EQ(m.links[0].name, "base");
  EXPECT_EQ(m.links[0].parentJoint, -1);
  EXPECT_EQ(m.joints[m.dofJoints[0]].name, "shoulder");
  EXPECT_EQ(m.joints[m.dofJoints[1]].name, "elbow");
  const Joint& shoulder = m.joints[m.jointIndex("shoulder")];
  EXPECT_EQ(shoulder.type, JointType::Revolute);
  EXPECT_DOUBLE_EQ(shoulder.lower, -3.0);
  EXPECT_DOUBLE_EQ(shoulder.upper, 3.0);
  const Joint& elbow = m.joints[m.jointIndex("elbow")];
  EXPECT_EQ(elbow.type, JointType::Continuous);
  EXPECT_DOUBLE_EQ(elbow.lower, -M_PI);
  EXPECT_DOUBLE_EQ(elbow.upper, M_PI);
  EXPECT_TRUE(elbow.axis.isApprox(Eigen::Vector3d::UnitZ())) << "axes are normalised";
  EXPECT_EQ(m.joints[m.jointIndex("tip_joint")].dof, -1);
  EXPECT_EQ(m.linkIndex("nothing"), -1);
  EXPECT_EQ(m.jointIndex("nothing"), -1);
}

TEST(PlanarArm, KeepsPrimitiveGeometryWithOrigins) {
  const Model m = planar2R();
  const Link& link1 = m.links[m.linkIndex("link1")];
  ASSERT_EQ(link1.collision.size(), 1u);
  EXPECT_EQ(link1.collision[0].kind, Geometry::Kind::Box);
  EXPECT_TRUE(link1.collision[0].size.isApprox(Eigen::Vector3d(1, 0.1, 0.1)));
  EXPECT_TRUE(link1.collision[0].origin.translation().isApprox(Eigen::Vector3d(0.5, 0, 0)));
  const Link& link2 = m.links[m.linkIndex("link2")];
  ASSERT_EQ(link2.collision.size(), 1u);
  EXPECT_EQ(link2.collision[0].kind, Geometry::Kind::Cylinder);
  EXPECT_DOUBLE_EQ(link2.collision[0].size.x(), 0.05);
  EXPECT_DOUBLE_EQ(link2.collision[0].size.y(), 0.5);
  // The pitch of pi/2 turns the cylinder's z axis onto the link's x axis.
  EXPECT_TRUE((link2.collision[0].origin.linear() * Eigen::Vector3d::UnitZ())
                  .isApprox(Eigen::Vector3d(1, 0, 0), 1e-9));
  ASSERT_EQ(link2.visual.size(), 1u);
  EXPECT_EQ(link2.visual[0].kind, Geometry::Kind::Sphere);
  EXPECT_DOUBLE_EQ(link2.visual[0].size.x(), 0.07);
}

TEST(PlanarArm, ForwardKinematicsMatchesCosSinFormulas) {
  const Model m = planar2R();
  Data d(m);
  const int link2 = m.linkIndex("link2"), tip = m.linkIndex("tip");
  const std::vector<std::vector<double>> qs{{0, 0},      {M_PI / 2, 0}, {0, M_PI / 2},
                                            {0.3, -1.1}, {-2.5, 2.0},   {M_PI, M_PI}};
  for (const auto& q : qs) {
    forwardKinematics(m, d, Eigen::Isometry3d::Identity(), q.data());
    const Eigen::Vector3d elbow(std::cos(q[0]), std::sin(q[0]), 0);
    const Eigen::Vector3d end(std::cos(q[0]) + 0.5 * std::cos(q[0] + q[1]),
                              std::sin(q[0]) + 0.5 * std::sin(q[0] + q[1]), 0);
    EXPECT_NEAR((d.linkPose[link2].translation() - elbow).norm(), 0, kTol) << q[0] << " " << q[1];
    EXPECT_NEAR((d.linkPose[tip].translation() - end).norm(), 0, kTol) << q[0] << " " << q[1];
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(q[0] + q[1], Eigen::Vector3d::UnitZ()).matrix();
    EXPECT_TRUE(d.linkPose[tip].linear().isApprox(rot, 1e-12));
    EXPECT_DOUBLE_EQ(d.jointValue[m.jointIndex("elbow")], q[1]);
  }
}

TEST(PlanarArm, PosingALinkAndItsAncestorsLeavesTheOtherLinksAlone) {
  const Model m = planar2R();
  const int link1 = m.linkIndex("link1"), link2 = m.linkIndex("link2"), tip = m.linkIndex("tip");
  EXPECT_EQ(withAncestors(m, {link1}), (std::vector<int>{0, link1}));
  EXPECT_EQ(withAncestors(m, {link2, link1}), (std::vector<int>{0, link1, link2}));
  EXPECT_EQ(withAncestors(m, {}), std::vector<int>{});

  const std::vector<double> q{0.3, -1.1};
  Data all(m), some(m);
  forwardKinematics(m, all, Eigen::Isometry3d::Identity(), q.data());
  const Eigen::Isometry3d untouched = Eigen::Translation3d(7, 7, 7) * Eigen::Isometry3d::Identity();
  for (auto& pose : some.linkPose) pose = untouched;
  forwardKinematics(m, some, Eigen::Isometry3d::Identity(), q.data(), withAncestors(m, {link2}));
  EXPECT_TRUE(some.linkPose[link2].isApprox(all.linkPose[link2], 1e-12));
  EXPECT_TRUE(some.linkPose[tip].isApprox(untouched, 0.0));
}

TEST(PlanarArm, BasePoseMovesTheWholeArm) {
  const Model m = planar2R();
  Data d(m);
  const Eigen::Isometry3d base =
      Eigen::Translation3d(2, -1, 0.5) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  const double q[2] = {0.4, 0.9};
  forwardKinematics(m, d, base, q);
  const Eigen::Vector3d local(std::cos(0.4) + 0.5 * std::cos(1.3),
                              std::sin(0.4) + 0.5 * std::sin(1.3), 0);
  EXPECT_NEAR((d.linkPose[m.linkIndex("tip")].translation() - base * local).norm(), 0, kTol);
  EXPECT_TRUE(d.linkPose[0].isApprox(base));
}

// A slider with two mimics: `follower` = -2 * slide + 0.1, and `second`
// mimics `follower` (so second = 0.5 * follower = -slide + 0.05).
const char* kMimic = R"(<robot name="mimic">
  <link name="base"/><link name="carriage"/><link name="follower_link"/><link name="second_link"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="carriage"/>
    <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="follower" type="prismatic">
    <parent link="base"/><child link="follower_link"/><origin xyz="0 1 0"/>
    <axis xyz="0 0 1"/><limit lower="-5" upper="5" effort="1" velocity="1"/>
    <mimic joint="slide" multiplier="-2" offset="0.1"/>
  </joint>
  <joint name="second" type="revolute">
    <parent link="follower_link"/><child link="second_link"/>
    <axis xyz="0 0 1"/><limit lower="-5" upper="5" effort="1" velocity="1"/>
    <mimic joint="follower" multiplier="0.5"/>
  </joint>
</robot>)";

TEST(MimicJoint, FollowsItsMasterAndIsNotADof) {
  const Model m = parseUrdfString(kMimic, ".", PackagePath{});
  ASSERT_EQ(m.dofCount(), 1u);
  const Joint& follower = m.joints[m.jointIndex("follower")];
  EXPECT_EQ(follower.dof, -1);
  EXPECT_EQ(follower.mimicOf, m.jointIndex("slide"));
  Data d(m);
  for (const double s : {-0.8, 0.0, 0.35}) {
    forwardKinematics(m, d, Eigen::Isometry3d::Identity(), &s);
    EXPECT_DOUBLE_EQ(d.jointValue[m.jointIndex("follower")], -2 * s + 0.1);
    EXPECT_NEAR(
        (d.linkPose[m.linkIndex("carriage")].translation() - Eigen::Vector3d(s, 0, 0)).norm(), 0,
        kTol);
    EXPECT_NEAR((d.linkPose[m.linkIndex("follower_link")].translation() -
                 Eigen::Vector3d(0, 1, -2 * s + 0.1))
                    .norm(),
                0, kTol);
  }
}

TEST(MimicJoint, ChainsOfMimicsAreCollapsedOntoTheDof) {
  const Model m = parseUrdfString(kMimic, ".", PackagePath{});
  const Joint& second = m.joints[m.jointIndex("second")];
  EXPECT_EQ(second.mimicOf, m.jointIndex("slide"));
  EXPECT_DOUBLE_EQ(second.multiplier, -1.0);
  EXPECT_DOUBLE_EQ(second.offset, 0.05);
  Data d(m);
  const double s = 0.3;
  forwardKinematics(m, d, Eigen::Isometry3d::Identity(), &s);
  EXPECT_DOUBLE_EQ(d.jointValue[m.jointIndex("second")], -0.3 + 0.05);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(-0.25, Eigen::Vector3d::UnitZ()).matrix();
  EXPECT_TRUE(d.linkPose[m.linkIndex("second_link")].linear().isApprox(rot, 1e-12));
}

TEST(MimicJoint, OfAnUnknownJointIsAnInputErrorNamingIt) {
  std::string xml = kMimic;
  xml.replace(xml.find("joint=\"slide\""), 13, "joint=\"ghost\"");
  try {
    parseUrdfString(xml, ".", PackagePath{}, BaseType::Fixed, "mimic.urdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mimic.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ghost"), std::string::npos) << e.what();
  }
}

TEST(DataBuffers, AreSizedByTheModel) {
  const Model m = planar2R();
  const Data d(m);
  EXPECT_EQ(d.linkPose.size(), m.links.size());
  EXPECT_EQ(d.jointValue.size(), m.joints.size());
}

}  // namespace
}  // namespace qmp::robot
