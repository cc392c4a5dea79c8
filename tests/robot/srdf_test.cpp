// The MoveIt SRDFs of the Panda and Baxter: disabled pairs and groups.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmp/error.h"
#include "qmp/robot/srdf.h"
#include "qmp/robot/urdf.h"
#include "robot_test_util.h"

namespace qmp::robot {
namespace {

using test::assetsDir;

Model load(const std::string& relative) {
  return loadUrdf(assetsDir() + "/" + relative, PackagePath{});
}

std::vector<int> range(int from, int to) {
  std::vector<int> v;
  for (int i = from; i < to; ++i) v.push_back(i);
  return v;
}

TEST(PandaSrdf, LoadsAllDisabledPairsAndTheArmGroupIsTheSevenArmDofs) {
  SKIP_WITHOUT_ASSETS();
  const Model m = load("panda/panda.urdf");
  const Srdf s = loadSrdf(assetsDir() + "/panda/panda.srdf", m);
  EXPECT_EQ(s.disabledCollisions.size(), 34u);
  EXPECT_TRUE(s.warnings.empty());
  const auto pairs = disabledLinkPairs(s, m);
  ASSERT_EQ(pairs.size(), 34u);
  for (const auto& [a, b] : pairs) {
    EXPECT_LE(a, b);
    EXPECT_GE(a, 0);
  }
  const Srdf::Group* arm = s.group("panda_arm");
  ASSERT_NE(arm, nullptr);
  ASSERT_EQ(arm->chains.size(), 1u);
  EXPECT_EQ(arm->chains[0].baseLink, "panda_link0");
  EXPECT_EQ(arm->chains[0].tipLink, "panda_link8");
  EXPECT_EQ(groupDofs(s, m, "panda_arm"), range(0, 7));
  EXPECT_EQ(groupDofs(s, m, "hand"), std::vector<int>{7});
  EXPECT_EQ(groupDofs(s, m, "panda_arm_hand"), range(0, 8));
  EXPECT_THROW(groupDofs(s, m, "no_group"), InputError);
}

TEST(BaxterSrdf, LoadsAllDisabledPairsAndBothArmsAreFourteenDofsWithoutTheHead) {
  SKIP_WITHOUT_ASSETS();
  const Model m = load("baxter/baxter.urdf");
  const Srdf s = loadSrdf(assetsDir() + "/baxter/baxter.srdf", m);
  EXPECT_EQ(s.disabledCollisions.size(), 266u);
  EXPECT_EQ(disabledLinkPairs(s, m).size(), 266u);
  const std::vector<int> both = groupDofs(s, m, "both_arms");
  EXPECT_EQ(both.size(), 14u);
  const int head = m.joints[m.jointIndex("head_pan")].dof;
  for (const int d : both) EXPECT_NE(d, head);
  EXPECT_EQ(groupDofs(s, m, "left_arm").size(), 7u);
  const Srdf::Group* both_arms = s.group("both_arms");
  ASSERT_NE(both_arms, nullptr);
  EXPECT_EQ(both_arms->subgroups, (std::vector<std::string>{"right_arm", "left_arm"}));
}

const char* kTwoLinks =
    "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='continuous'>"
    "<parent link='a'/><child link='b'/></joint></robot>";

std::string messageOf(const std::string& srdf) {
  const Model m = parseUrdfString(kTwoLinks, ".", PackagePath{});
  try {
    parseSrdfString(srdf, m, "r.srdf");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for " << srdf;
  return {};
}

TEST(SrdfErrors, AnUnknownLinkInADisabledPairNamesTheFileAndTheLink) {
  const std::string msg = messageOf(
      "<robot name='r'>\n<disable_collisions link1='a' link2='wheel' reason='Never'/>\n"
      "</robot>");
  EXPECT_NE(msg.find("r.srdf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'wheel'"), std::string::npos) << msg;
}

TEST(SrdfErrors, MissingAttributesUnknownJointsAndUnknownSubgroupsAreNamed) {
  EXPECT_NE(messageOf("<robot><disable_collisions link1='a'/></robot>").find("'link2'"),
            std::string::npos);
  EXPECT_NE(
      messageOf("<robot><group name='g'><joint name='elbow'/></group></robot>").find("'elbow'"),
      std::string::npos);
  EXPECT_NE(messageOf("<robot><group name='g'><group name='h'/></group></robot>").find("'h'"),
            std::string::npos);
  EXPECT_NE(messageOf("<robot><group").find("malformed"), std::string::npos);
}

TEST(SrdfErrors, AMissingFileIsNamed) {
  const Model m = parseUrdfString(kTwoLinks, ".", PackagePath{});
  try {
    loadSrdf("/no/such/robot.srdf", m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/robot.srdf"), std::string::npos);
  }
}

TEST(SrdfErrors, ARobotNameThatDiffersFromTheUrdfIsAnErrorNamingBoth) {
  const Model m = parseUrdfString(kTwoLinks, ".", PackagePath{});
  try {
    parseSrdfString("<robot name='other'><disable_collisions link1='a' link2='b'/></robot>", m,
                    "r.srdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("r.srdf: ", 0), 0u) << msg;
    EXPECT_NE(msg.find("'other'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'" + m.name + "'"), std::string::npos) << msg;
  }
}

TEST(SrdfErrors, ADirectoryIsNamedAsOne) {
  const Model m = parseUrdfString(kTwoLinks, ".", PackagePath{});
  try {
    loadSrdf(::testing::TempDir(), m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace qmp::robot
