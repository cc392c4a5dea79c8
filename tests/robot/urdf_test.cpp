// Loading the real Panda, KUKA LWR and Baxter URDFs, with link poses checked
// against transform chains written out here from the URDF numbers; and the
// loader's error messages.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmp/error.h"
#include "qmp/robot/urdf.h"
#include "robot_test_util.h"

namespace qmp::robot {
namespace {

using test::assetsDir;
using test::Rpy;
using test::Rx;
using test::Rz;
using test::T;

constexpr double kTol = 1e-9;

Model loadAsset(const std::string& relative) {
  return loadUrdf(assetsDir() + "/" + relative, PackagePath::fromEnvironment());
}

std::vector<double> poseOf(const Model& m, const std::vector<double>& q, const std::string& link,
                           Eigen::Isometry3d* out) {
  Data d(m);
  forwardKinematics(m, d, Eigen::Isometry3d::Identity(), q.data());
  *out = d.linkPose[m.linkIndex(link)];
  return d.jointValue;
}

void expectPose(const Eigen::Isometry3d& got, const Eigen::Isometry3d& want, const char* what) {
  EXPECT_NEAR((got.translation() - want.translation()).norm(), 0, kTol)
      << what << ": got " << got.translation().transpose() << ", want "
      << want.translation().transpose();
  EXPECT_NEAR((got.linear() - want.linear()).norm(), 0, kTol) << what;
}

TEST(PandaUrdf, HasSevenArmDofsPlusOneFingerDofWithTheOtherFingerAMimic) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("panda/panda.urdf");
  EXPECT_EQ(m.name, "panda");
  EXPECT_EQ(m.links.size(), 12u);
  EXPECT_EQ(m.joints.size(), 11u);
  ASSERT_EQ(m.dofCount(), 8u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(m.joints[m.dofJoints[i]].name, "panda_joint" + std::to_string(i + 1));
  }
  EXPECT_EQ(m.joints[m.dofJoints[7]].name, "panda_finger_joint1");
  const Joint& finger2 = m.joints[m.jointIndex("panda_finger_joint2")];
  EXPECT_EQ(finger2.mimicOf, m.jointIndex("panda_finger_joint1"));
  EXPECT_DOUBLE_EQ(finger2.multiplier, 1.0);
  EXPECT_DOUBLE_EQ(finger2.offset, 0.0);
  const Joint& j4 = m.joints[m.jointIndex("panda_joint4")];
  EXPECT_DOUBLE_EQ(j4.lower, -3.1416);
  EXPECT_DOUBLE_EQ(j4.upper, 0.0873);
  EXPECT_TRUE(m.warnings.empty());
}

TEST(PandaUrdf, MeshPathsResolveNextToTheUrdf) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("panda/panda.urdf");
  const Link& link0 = m.links[m.linkIndex("panda_link0")];
  ASSERT_EQ(link0.collision.size(), 1u);
  EXPECT_EQ(link0.collision[0].kind, Geometry::Kind::Mesh);
  const std::string want = std::filesystem::path(assetsDir() + "/panda/meshes/collision/link0.stl")
                               .lexically_normal()
                               .string();
  EXPECT_EQ(link0.collision[0].meshPath, want);
  ASSERT_EQ(link0.visual.size(), 1u);
  EXPECT_EQ(link0.visual[0].meshPath, want) << "visual mesh names are kept for a viewer";
  // The right finger's mesh is turned by pi about z.
  const Link& right = m.links[m.linkIndex("panda_rightfinger")];
  ASSERT_EQ(right.collision.size(), 1u);
  EXPECT_NEAR((right.collision[0].origin.linear() - Rz(3.14159265359).linear()).norm(), 0, 1e-9);
}

// panda_link4 = T(0,0,.333) Rz(q1) Rx(-pi/2) Rz(q2) T(0,-.316,0) Rx(pi/2) Rz(q3)
//               T(.0825,0,0) Rx(pi/2) Rz(q4)
Eigen::Isometry3d pandaLink4(const std::vector<double>& q) {
  const double h = 1.57079632679;
  return T(0, 0, 0.333) * Rz(q[0]) * Rx(-h) * Rz(q[1]) * T(0, -0.316, 0) * Rx(h) * Rz(q[2]) *
         T(0.0825, 0, 0) * Rx(h) * Rz(q[3]);
}

Eigen::Isometry3d pandaLink8(const std::vector<double>& q) {
  const double h = 1.57079632679;
  return pandaLink4(q) * T(-0.0825, 0.384, 0) * Rx(-h) * Rz(q[4]) * Rx(h) * Rz(q[5]) *
         T(0.088, 0, 0) * Rx(h) * Rz(q[6]) * T(0, 0, 0.107);
}

TEST(PandaUrdf, LinkPosesMatchTheHandWrittenChain) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("panda/panda.urdf");
  Eigen::Isometry3d pose;

  std::vector<double> q(8, 0.0);
  poseOf(m, q, "panda_link4", &pose);
  EXPECT_NEAR((pose.translation() - Eigen::Vector3d(0.0825, 0, 0.649)).norm(), 0, kTol);
  expectPose(pose, pandaLink4(q), "link4, q = 0");
  poseOf(m, q, "panda_link8", &pose);
  EXPECT_NEAR((pose.translation() - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 0, kTol);
  expectPose(pose, pandaLink8(q), "link8, q = 0");

  q[0] = M_PI / 2;
  poseOf(m, q, "panda_link4", &pose);
  EXPECT_NEAR((pose.translation() - Eigen::Vector3d(0, 0.0825, 0.649)).norm(), 0, kTol);
  expectPose(pose, pandaLink4(q), "link4, q1 = pi/2");

  q = {0.3, -0.5, 0.2, -1.8, 0.4, 1.2, -0.7, 0.02};
  poseOf(m, q, "panda_link8", &pose);
  expectPose(pose, pandaLink8(q), "link8, general q");
  poseOf(m, q, "panda_hand", &pose);
  expectPose(pose, pandaLink8(q) * Rz(-0.785398163397), "hand, general q");
}

TEST(PandaUrdf, TheMimicFingerMovesOppositeToTheMasterFinger) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("panda/panda.urdf");
  const std::vector<double> q{0.3, -0.5, 0.2, -1.8, 0.4, 1.2, -0.7, 0.03};
  Eigen::Isometry3d left, right;
  const std::vector<double> values = poseOf(m, q, "panda_leftfinger", &left);
  poseOf(m, q, "panda_rightfinger", &right);
  EXPECT_DOUBLE_EQ(values[m.jointIndex("panda_finger_joint2")], 0.03);
  const Eigen::Isometry3d hand = pandaLink8(q) * Rz(-0.785398163397);
  expectPose(left, hand * T(0, 0, 0.0584) * T(0, 0.03, 0), "left finger");
  expectPose(right, hand * T(0, 0, 0.0584) * T(0, -0.03, 0), "right finger");
  EXPECT_NEAR((left.translation() - right.translation()).norm(), 0.06, kTol);
}

TEST(KukaLwrUrdf, HasSevenDofsAndAStraightArmAtZero) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("kuka_lwr/kuka_lwr.urdf");
  ASSERT_EQ(m.dofCount(), 7u);
  EXPECT_EQ(m.links.front().name, "lwr_arm_base_link");
  const Link& base = m.links.front();
  ASSERT_EQ(base.collision.size(), 1u);
  EXPECT_TRUE(base.collision[0].scale.isApprox(Eigen::Vector3d(0.9, 0.9, 0.9)));
  EXPECT_TRUE(base.collision[0].origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.01)));
  ASSERT_EQ(base.visual.size(), 1u);
  EXPECT_TRUE(base.visual[0].scale.isApprox(Eigen::Vector3d(100, 100, 100)));

  Eigen::Isometry3d pose;
  const std::vector<double> zero(7, 0.0);
  const double heights[] = {0.11, 0.31, 0.51, 0.71, 0.91, 1.10, 1.178};
  for (int i = 1; i <= 7; ++i) {
    poseOf(m, zero, "lwr_arm_" + std::to_string(i) + "_link", &pose);
    EXPECT_NEAR((pose.translation() - Eigen::Vector3d(0, 0, heights[i - 1])).norm(), 0, kTol) << i;
  }
}

TEST(KukaLwrUrdf, BendingTheSecondJointByHalfPiLaysTheArmAlongMinusX) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("kuka_lwr/kuka_lwr.urdf");
  std::vector<double> q(7, 0.0);
  q[1] = M_PI / 2;  // lwr_arm_1_joint, axis (0, -1, 0)
  Eigen::Isometry3d pose;
  poseOf(m, q, "lwr_arm_3_link", &pose);
  EXPECT_NEAR((pose.translation() - Eigen::Vector3d(-0.2, 0, 0.31)).norm(), 0, kTol);
  poseOf(m, q, "lwr_tool_mount", &pose);
  EXPECT_NEAR((pose.translation() - Eigen::Vector3d(-0.868, 0, 0.31)).norm(), 0, kTol);

  // A general configuration against the chain of URDF origins and axes.
  q = {0.4, -0.7, 1.1, 0.9, -0.3, 0.5, 2.0};
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), y = Eigen::Vector3d::UnitY();
  auto R = [](double a, const Eigen::Vector3d& axis) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(a, axis));
  };
  const Eigen::Isometry3d want = T(0, 0, 0.11) * R(q[0], z) * T(0, 0, 0.2) * R(q[1], -y) *
                                 T(0, 0, 0.2) * R(q[2], z) * T(0, 0, 0.2) * R(q[3], y) *
                                 T(0, 0, 0.2) * R(q[4], z) * T(0, 0, 0.19) * R(q[5], -y) *
                                 T(0, 0, 0.078) * R(q[6], z);
  poseOf(m, q, "lwr_tool_mount", &pose);
  expectPose(pose, want, "tool mount, general q");
}

TEST(BaxterUrdf, HasFourteenArmDofsPlusHeadPan) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("baxter/baxter.urdf");
  EXPECT_EQ(m.links.size(), 49u);
  EXPECT_EQ(m.joints.size(), 48u);
  ASSERT_EQ(m.dofCount(), 15u);
  EXPECT_EQ(m.links.front().name, "base");
  int arm = 0;
  for (const int j : m.dofJoints) {
    const std::string& n = m.joints[j].name;
    if (n.rfind("left_", 0) == 0 || n.rfind("right_", 0) == 0) ++arm;
  }
  EXPECT_EQ(arm, 14);
  EXPECT_GE(m.jointIndex("head_pan"), 0);
  EXPECT_GE(m.joints[m.jointIndex("head_pan")].dof, 0);
  const Link& upper = m.links[m.linkIndex("left_upper_shoulder")];
  ASSERT_FALSE(upper.collision.empty());
  EXPECT_EQ(upper.collision[0].kind, Geometry::Kind::Cylinder);
  EXPECT_DOUBLE_EQ(upper.collision[0].size.x(), 0.06);
}

// left_upper_forearm = [left_torso_arm_mount] [left_s0] Rz [left_s1] Rz [left_e0] Rz
//                      [left_e1] Rz [left_w0] Rz, with torso_t0 the identity.
Eigen::Isometry3d baxterLeftForearm(const double* q) {
  const double h = 1.57079632679;
  return T(0.024645, 0.219645, 0.118588) * Rpy(0, 0, 0.7854) * T(0.055695, 0, 0.011038) * Rz(q[0]) *
         T(0.069, 0, 0.27035) * Rpy(-h, 0, 0) * Rz(q[1]) * T(0.102, 0, 0) * Rpy(h, 0, h) *
         Rz(q[2]) * T(0.069, 0, 0.26242) * Rpy(-h, -h, 0) * Rz(q[3]) * T(0.10359, 0, 0) *
         Rpy(h, 0, h) * Rz(q[4]);
}

TEST(BaxterUrdf, LeftArmPosesMatchTheHandWrittenChain) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("baxter/baxter.urdf");
  const char* names[] = {"left_s0", "left_s1", "left_e0", "left_e1", "left_w0"};
  for (const double scale : {0.0, 1.0}) {
    const double arm[5] = {0.3 * scale, -0.5 * scale, 1.2 * scale, 0.8 * scale, -0.4 * scale};
    std::vector<double> q(m.dofCount(), 0.0);
    for (int i = 0; i < 5; ++i) q[m.joints[m.jointIndex(names[i])].dof] = arm[i];
    q[m.joints[m.jointIndex("head_pan")].dof] = 0.5 * scale;  // must not move the arm
    Eigen::Isometry3d pose;
    poseOf(m, q, "left_upper_shoulder", &pose);
    EXPECT_NEAR(
        (pose.translation() - Eigen::Vector3d(0.024645 + 0.055695 * std::cos(0.7854),
                                              0.219645 + 0.055695 * std::sin(0.7854), 0.129626))
            .norm(),
        0, kTol);
    poseOf(m, q, "left_upper_forearm", &pose);
    expectPose(pose, baxterLeftForearm(arm), scale == 0.0 ? "forearm, q = 0" : "forearm, q");
  }
}

TEST(BaxterUrdf, PosingOnlyTheLeftArmAndItsAncestorsGivesTheFullSweepsPoses) {
  SKIP_WITHOUT_ASSETS();
  const Model m = loadAsset("baxter/baxter.urdf");
  const int forearm = m.linkIndex("left_lower_forearm");
  const int shoulder = m.linkIndex("left_upper_shoulder");
  ASSERT_GE(forearm, 0);
  const std::vector<int> links = withAncestors(m, {forearm, shoulder});
  // The chain from the root: sorted, each link's parent in the list, the
  // root first, and nothing of the right arm or the head.
  ASSERT_FALSE(links.empty());
  EXPECT_EQ(links.front(), 0);
  EXPECT_TRUE(std::is_sorted(links.begin(), links.end()));
  for (const int i : links) {
    const int j = m.links[static_cast<std::size_t>(i)].parentJoint;
    if (j < 0) continue;
    const int parent = m.joints[static_cast<std::size_t>(j)].parentLink;
    EXPECT_TRUE(std::binary_search(links.begin(), links.end(), parent)) << m.links[i].name;
  }
  EXPECT_FALSE(std::binary_search(links.begin(), links.end(), m.linkIndex("right_upper_shoulder")));
  EXPECT_FALSE(std::binary_search(links.begin(), links.end(), m.linkIndex("head")));

  std::vector<double> q(m.dofCount());
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = 0.1 * static_cast<double>(i) - 0.6;
  Data all(m), some(m);
  forwardKinematics(m, all, Eigen::Isometry3d::Identity(), q.data());
  const Eigen::Isometry3d untouched = Eigen::Translation3d(7, 7, 7) * Eigen::Isometry3d::Identity();
  for (auto& pose : some.linkPose) pose = untouched;
  forwardKinematics(m, some, Eigen::Isometry3d::Identity(), q.data(), links);
  for (const int i : links) expectPose(some.linkPose[i], all.linkPose[i], m.links[i].name.c_str());
  const int right = m.linkIndex("right_lower_forearm");
  expectPose(some.linkPose[right], untouched, "a link outside the list is not written");
}

// ---------------------------------------------------------------- errors

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(UrdfErrors, AMissingFileIsNamed) {
  const std::string msg = messageOf([] { loadUrdf("/no/such/robot.urdf", PackagePath{}); });
  EXPECT_TRUE(contains(msg, "/no/such/robot.urdf")) << msg;
}

TEST(UrdfErrors, MalformedXmlNamesTheFileAndLine) {
  test::TempDir dir("malformed");
  const std::string path =
      dir.write("bad.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
  const std::string msg = messageOf([&] { loadUrdf(path, PackagePath{}); });
  EXPECT_TRUE(contains(msg, path)) << msg;
  EXPECT_TRUE(contains(msg, "(line 2)")) << msg;
}

TEST(UrdfErrors, NoLinksANanLimitOrAnUrdfdomRejectionIsOneLineWithNothingLogged) {
  const std::string joint =
      "<link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/>"
      "<child link='b'/><axis xyz='0 0 1'/><limit lower='LOWER' upper='1' effort='1' "
      "velocity='1'/></joint>";
  auto withLower = [&](const std::string& lower) {
    std::string text = joint;
    return "<robot name='r'>" + text.replace(text.find("LOWER"), 5, lower) + "</robot>";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"<robot name='r'></robot>", "no <link>"},
      {withLower("nan"), "joint 'j': <limit> lower 'nan' is not a finite number"},
      {withLower("-inf"), "joint 'j': <limit> lower '-inf' is not a finite number"},
      {withLower("low"), "joint 'j': <limit> lower 'low' is not a finite number"},
      // Past qmp's own checks, rejected by urdfdom: its reason, not its log.
      {"<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='continuous'>"
       "<parent link='a'/><child link='b'/><axis xyz='0 0'/></joint></robot>",
       "r.urdf: urdfdom rejected the URDF: Malformed axis element for joint [j]"},
  };
  for (const auto& [xml, expected] : cases) {
    ::testing::internal::CaptureStderr();
    ::testing::internal::CaptureStdout();
    const std::string msg = messageOf(
        [&xml = xml] { parseUrdfString(xml, ".", PackagePath{}, BaseType::Fixed, "r.urdf"); });
    const std::string err = ::testing::internal::GetCapturedStderr();
    const std::string out = ::testing::internal::GetCapturedStdout();
    EXPECT_TRUE(contains(msg, expected)) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(err.empty()) << err;
    EXPECT_TRUE(out.empty()) << out;
  }
}

TEST(UrdfErrors, AJointThatIsItsOwnParentOrALoopOfJointsIsRejected) {
  const std::string links = "<link name='a'/><link name='b'/><link name='c'/>";
  auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name='" + name + "' type='fixed'><parent link='" + parent + "'/><child link='" +
           child + "'/></joint>";
  };
  const std::string self =
      "<robot name='r'>" + links + joint("ab", "a", "b") + joint("cc", "c", "c") + "</robot>";
  const std::string loop = "<robot name='r'>" + links + "<link name='d'/>" + joint("ab", "a", "b") +
                           joint("cd", "c", "d") + joint("dc", "d", "c") + "</robot>";
  for (const std::string& xml : {self, loop}) {
    const std::string msg =
        messageOf([&xml] { parseUrdfString(xml, ".", PackagePath{}, BaseType::Fixed, "r.urdf"); });
    EXPECT_TRUE(contains(msg, "r.urdf: joint '")) << msg;
    EXPECT_TRUE(contains(msg, "is on a loop of joints; a URDF must be a tree")) << msg;
  }
}

TEST(UrdfErrors, ANameThatTheTwoXmlParsersReadDifferentlyIsAnInputError) {
  // tinyxml2 keeps a bare '&'; urdfdom's TinyXML reads another name.
  const std::string xml =
      "<robot name='r'><link name='a'/><link name='b'/><joint name='j&k' type='fixed'>"
      "<parent link='a'/><child link='b'/></joint></robot>";
  const std::string msg =
      messageOf([&xml] { parseUrdfString(xml, ".", PackagePath{}, BaseType::Fixed, "r.urdf"); });
  EXPECT_TRUE(contains(msg, "r.urdf: ")) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(UrdfErrors, ADirectoryIsNamedAsOne) {
  const std::string msg = messageOf([] { loadUrdf(::testing::TempDir(), PackagePath{}); });
  EXPECT_TRUE(contains(msg, "is a directory")) << msg;
}

TEST(UrdfErrors, FloatingAndPlanarJointsAreRejectedBecauseTheProblemGivesTheBase) {
  for (const std::string type : {"floating", "planar"}) {
    const std::string xml =
        "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='" + type +
        "'><parent link='a'/><child link='b'/></joint></robot>";
    const std::string msg = messageOf(
        [&] { parseUrdfString(xml, ".", PackagePath{}, BaseType::Floating, "float.urdf"); });
    EXPECT_TRUE(contains(msg, "float.urdf")) << msg;
    EXPECT_TRUE(contains(msg, "'j'")) << msg;
    EXPECT_TRUE(contains(msg, type)) << msg;
  }
}

TEST(UrdfErrors, AnUnknownJointTypeOrLinkIsNamed) {
  const std::string ball =
      "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='ball'>"
      "<parent link='a'/><child link='b'/></joint></robot>";
  EXPECT_TRUE(contains(messageOf([&] { parseUrdfString(ball, ".", PackagePath{}); }), "'ball'"));
  const std::string ghost =
      "<robot name='r'><link name='a'/><joint name='j' type='fixed'>"
      "<parent link='a'/><child link='ghost'/></joint></robot>";
  EXPECT_TRUE(contains(messageOf([&] { parseUrdfString(ghost, ".", PackagePath{}); }), "'ghost'"));
  EXPECT_TRUE(
      contains(messageOf([] { parseUrdfString("<world/>", ".", PackagePath{}); }), "<robot>"));
}

TEST(UrdfErrors, TwoRootsOrTwoParentsAreRejectedBecauseAUrdfIsATree) {
  const std::string forest = "<robot name='r'><link name='a'/><link name='b'/></robot>";
  const std::string msg = messageOf([&] { parseUrdfString(forest, ".", PackagePath{}); });
  EXPECT_TRUE(contains(msg, "'a'") && contains(msg, "'b'")) << msg;
  const std::string twoParents =
      "<robot name='r'><link name='a'/><link name='b'/><link name='c'/>"
      "<joint name='j1' type='fixed'><parent link='a'/><child link='c'/></joint>"
      "<joint name='j2' type='fixed'><parent link='b'/><child link='c'/></joint></robot>";
  const std::string msg2 = messageOf([&] { parseUrdfString(twoParents, ".", PackagePath{}); });
  EXPECT_TRUE(contains(msg2, "'c'") && contains(msg2, "'j2'")) << msg2;
}

TEST(UrdfErrors, AMissingCollisionMeshNamesTheUrdfTheLinkAndThePath) {
  test::TempDir dir("missing_mesh");
  const std::string path = dir.write(
      "r.urdf",
      "<robot name='r'><link name='body'><collision><geometry><mesh filename='meshes/gone.stl'/>"
      "</geometry></collision></link></robot>");
  const std::string msg = messageOf([&] { loadUrdf(path, PackagePath{}); });
  EXPECT_TRUE(contains(msg, path)) << msg;
  EXPECT_TRUE(contains(msg, "'body'")) << msg;
  EXPECT_TRUE(contains(msg, (dir.path / "meshes/gone.stl").string())) << msg;
}

TEST(UrdfErrors, AMissingVisualMeshIsAWarningNotAnError) {
  test::TempDir dir("missing_visual");
  const std::string path =
      dir.write("r.urdf",
                "<robot name='r'><link name='body'><visual><geometry><mesh filename='gone.dae'/>"
                "</geometry></visual></link></robot>");
  const Model m = loadUrdf(path, PackagePath{});
  EXPECT_TRUE(m.links[0].visual.empty());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_TRUE(contains(m.warnings[0], "gone.dae")) << m.warnings[0];
}

}  // namespace
}  // namespace qmp::robot
