#include "qmp/collision/robot_checker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "collision_test_util.h"

namespace {

using namespace qmp::collision;
using qmp::collision::test::at;
using qmp::collision::test::ModelBuilder;
using qmp::collision::test::planarArm;
using qmp::robot::JointType;

const Eigen::Isometry3d kOrigin = Eigen::Isometry3d::Identity();
const double kStraight[2] = {0.0, 0.0};
const double kFolded[2] = {0.0, M_PI};

std::shared_ptr<const World> noObstacles() { return std::make_shared<const World>(); }

bool hasContact(const std::vector<Contact>& contacts, const std::string& a, const std::string& b) {
  return std::any_of(contacts.begin(), contacts.end(), [&](const Contact& c) {
    return (c.linkA == a && c.other == b) || (c.linkA == b && c.other == a);
  });
}

TEST(RobotCollisionChecker, DetectsATwoLinkArmFoldedOntoItsBase) {
  const RobotCollisionChecker checker(planarArm(), noObstacles());
  EXPECT_TRUE(checker.isFree(kOrigin, kStraight));
  EXPECT_FALSE(checker.isFree(kOrigin, kFolded));
}

TEST(RobotCollisionChecker, DoesNotReportAdjacentLinksThatOverlapAtTheirJoint) {
  const RobotCollisionChecker checker(planarArm(), noObstacles());
  const std::vector<Contact> contacts = checker.contacts(kOrigin, kFolded);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].kind, Contact::Kind::Link);
  EXPECT_TRUE(hasContact(contacts, "base", "link2"));
  EXPECT_FALSE(hasContact(contacts, "link1", "link2"));  // folded over each other, but adjacent
  EXPECT_EQ(checker.selfPairs().size(), 1u);             // base-link2 only
}

TEST(RobotCollisionChecker, HonoursDisabledPairs) {
  const RobotCollisionChecker checker(planarArm(), noObstacles(), {}, {{"link2", "base"}});
  EXPECT_TRUE(checker.isFree(kOrigin, kFolded));
  EXPECT_TRUE(checker.selfPairs().empty());
}

TEST(RobotCollisionChecker, SkipsDisabledPairsThatNameNoLink) {
  const RobotCollisionChecker checker(planarArm(), noObstacles(), {}, {{"base", "gripper"}});
  EXPECT_FALSE(checker.isFree(kOrigin, kFolded));
}

TEST(RobotCollisionChecker, IgnoresSelfContactsWhenSelfCollisionIsOff) {
  const RobotCollisionChecker checker(planarArm(), noObstacles(), {}, {}, false);
  EXPECT_TRUE(checker.isFree(kOrigin, kFolded));
}

TEST(RobotCollisionChecker, ChecksOnlyActiveLinks) {
  auto world = World::Builder().addBox("post", {0.2, 0.2, 1.0}, at(1.5, 0, 0)).build();
  const RobotCollisionChecker all(planarArm(), world);
  const RobotCollisionChecker lower(planarArm(), world, {true, true, false});
  EXPECT_FALSE(all.isFree(kOrigin, kStraight));  // link2 hits the post
  EXPECT_TRUE(lower.isFree(kOrigin, kStraight));
  EXPECT_TRUE(lower.isFree(kOrigin, kFolded));
}

TEST(RobotCollisionChecker, NamesTheLinkAndTheObstacleItTouches) {
  auto world = World::Builder()
                   .addBox("table", {1.0, 1.0, 0.2}, at(1.6, 0, 0))
                   .addBox("wall", {0.1, 5.0, 1.0}, at(-3, 0, 0))
                   .build();
  const RobotCollisionChecker checker(planarArm(), world);
  const std::vector<Contact> contacts = checker.contacts(kOrigin, kStraight);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].linkA, "link2");
  EXPECT_EQ(contacts[0].other, "table");
  EXPECT_EQ(contacts[0].kind, Contact::Kind::Obstacle);
  EXPECT_EQ(describe(contacts[0]), "link 'link2' touches obstacle 'table'");
  EXPECT_TRUE(checker.contacts(kOrigin, std::array<double, 2>{M_PI / 2, 0.0}.data()).empty());
}

TEST(RobotCollisionChecker, ListsObstacleAndSelfContactsTogether) {
  auto world = World::Builder().addBox("table", {0.4, 0.4, 0.2}, at(0.5, 0, 0)).build();
  const RobotCollisionChecker checker(planarArm(), world);
  const std::vector<Contact> contacts = checker.contacts(kOrigin, kFolded);
  EXPECT_TRUE(hasContact(contacts, "link1", "table"));
  EXPECT_TRUE(hasContact(contacts, "link2", "table"));
  EXPECT_TRUE(hasContact(contacts, "base", "link2"));
  EXPECT_EQ(contacts.size(), 3u);
  EXPECT_EQ(describe(contacts.back()), "link 'base' touches link 'link2'");
}

TEST(RobotCollisionChecker, MovesTheRobotWithItsBasePose) {
  auto world = World::Builder().addBox("table", {1.0, 1.0, 0.2}, at(1.5, 0, 0)).build();
  const RobotCollisionChecker checker(planarArm(), world);
  EXPECT_FALSE(checker.isFree(kOrigin, kStraight));
  EXPECT_TRUE(checker.isFree(at(0, 0, 0.5), kStraight));
}

TEST(RigidBodies, JoinLinksThroughFixedJointChains) {
  ModelBuilder b("base", {});
  b.add("a", "base", JointType::Revolute, at(0, 0, 0), Eigen::Vector3d::UnitZ(), {});
  b.add("b", "a", JointType::Fixed, at(1, 0, 0), Eigen::Vector3d::UnitZ(), {});
  b.add("c", "b", JointType::Fixed, at(1, 0, 0), Eigen::Vector3d::UnitZ(), {});
  b.add("d", "c", JointType::Prismatic, at(1, 0, 0), Eigen::Vector3d::UnitX(), {});
  const std::vector<int> body = rigidBodies(*b.build());
  EXPECT_EQ(body, (std::vector<int>{0, 1, 1, 1, 4}));
}

TEST(RobotCollisionChecker, TreatsLinksFixedToANeighbourAsAdjacent) {
  // base -revolute- link1 -revolute- link2 -fixed- tool: the tool rides on
  // link2, so it is adjacent to link1 (and never checked against link2).
  ModelBuilder b("base", {qmp::collision::test::box({0.2, 0.2, 0.1}, at(0, 0, 0))});
  const auto bar = [](double x) { return qmp::collision::test::box({0.8, 0.1, 0.1}, at(x, 0, 0)); };
  b.add("link1", "base", JointType::Revolute, at(0, 0, 0), Eigen::Vector3d::UnitZ(), {bar(0.5)});
  b.add("link2", "link1", JointType::Revolute, at(1, 0, 0), Eigen::Vector3d::UnitZ(), {bar(0.5)});
  b.add("tool", "link2", JointType::Fixed, at(1, 0, 0), Eigen::Vector3d::UnitZ(), {bar(0.5)});
  const RobotCollisionChecker checker(b.build(), noObstacles());
  std::vector<std::pair<int, int>> expected = {{0, 2}, {0, 3}};  // base-link2, base-tool
  EXPECT_EQ(checker.selfPairs(), expected);
}

TEST(RobotCollisionChecker, CopiesAnswerLikeTheOriginalFromTwoThreads) {
  auto world = World::Builder().addBox("table", {0.4, 0.4, 0.2}, at(1.2, 0.6, 0)).build();
  const RobotCollisionChecker original(planarArm(), world);
  constexpr int kSamples = 400;
  std::vector<std::array<double, 2>> qs(kSamples);
  std::vector<char> expected(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    qs[static_cast<std::size_t>(i)] = {-M_PI + 2 * M_PI * i / kSamples,
                                       std::fmod(7.3 * i, 2 * M_PI) - M_PI};
    expected[static_cast<std::size_t>(i)] =
        original.isFree(kOrigin, qs[static_cast<std::size_t>(i)].data());
  }
  ASSERT_GT(std::count(expected.begin(), expected.end(), 0), 10);
  ASSERT_GT(std::count(expected.begin(), expected.end(), 1), 10);
  std::vector<char> got[2] = {std::vector<char>(kSamples), std::vector<char>(kSamples)};
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t, checker = original]() {
      for (int k = 0; k < 5 * kSamples; ++k) {
        const int i = (t == 0 ? k : 5 * kSamples - 1 - k) % kSamples;
        got[t][static_cast<std::size_t>(i)] =
            checker.isFree(kOrigin, qs[static_cast<std::size_t>(i)].data());
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(got[0], expected);
  EXPECT_EQ(got[1], expected);
}

}  // namespace
