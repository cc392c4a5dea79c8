// OMPL.app .cfg problems read as OMPL.app reads them: the robot mesh
// centred at the mean of its vertices, COLLADA's up axis honoured, repeated
// [planner] and [benchmark] keys accepted; and the certificate's step taken
// from the geometry. The fixtures are in tests/problem/data/cfg/.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "qmp/collision/mesh.h"
#include "qmp/collision/world.h"
#include "qmp/error.h"
#include "qmp/problem/build.h"
#include "qmp/problem/spec_cfg.h"

namespace fs = std::filesystem;
namespace og = ompl::geometric;
namespace qp = qmp::problem;
using qmp::collision::loadMesh;
using qmp::collision::MeshLoadOptions;

namespace {

const std::string kData = QMP_SOURCE_DIR "/tests/problem/data/cfg/";

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

/// A .cfg of `robot` in `world` (absolute paths) from (x, y, z) to (5, 5, 5),
/// written to the test's own folder.
std::string writeCfg(const std::string& robot, const std::string& world, double x, double y,
                     double z, const std::string& extra = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "qmp_cfg_geometry_test" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::create_directories(dir);
  const fs::path path = dir / "problem.cfg";
  std::ofstream out(path);
  out << "[problem]\nrobot=" << kData << robot << "\n";
  if (!world.empty()) out << "world=" << kData << world << "\n";
  out << "start.x=" << x << "\nstart.y=" << y << "\nstart.z=" << z
      << "\nstart.axis.x=0\nstart.axis.y=0\nstart.axis.z=1\nstart.theta=0\n"
         "goal.x=5\ngoal.y=5\ngoal.z=5\ngoal.axis.x=0\ngoal.axis.y=0\ngoal.axis.z=1\n"
         "goal.theta=0\nvolume.min.x=-8\nvolume.min.y=-8\nvolume.min.z=-8\n"
         "volume.max.x=8\nvolume.max.y=8\nvolume.max.z=8\n"
      << extra;
  return path.string();
}

std::string buildError(const std::string& path) {
  try {
    qp::loadProblemFile(path);
  } catch (const qmp::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

void expectBounds(const qmp::collision::TriangleMesh& mesh, const Eigen::Vector3d& lower,
                  const Eigen::Vector3d& upper) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_TRUE(lo.isApprox(lower, 1e-6) || (lo - lower).norm() < 1e-6) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(upper, 1e-6) || (hi - upper).norm() < 1e-6) << hi.transpose();
}

bool hasNotice(const qp::Problem& p, const std::string& part) {
  return std::any_of(p.notices.begin(), p.notices.end(),
                     [&](const std::string& n) { return n.find(part) != std::string::npos; });
}

class CfgGeometry : public ::testing::Test {
 protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

}  // namespace

TEST_F(CfgGeometry, RobotMeshModelledOffItsOriginIsCentredAtItsVertexMean) {
  // offset_box.stl: x in [2, 3], y in [3, 3.5], z in [4, 4.25]. Uncentred,
  // the start would put it inside block.stl, and the build would fail.
  const qp::Problem p = qp::loadProblemFile(kData + "offset_robot.cfg");
  const auto& g = p.scene->model->links[0].collision.at(0);
  EXPECT_TRUE(g.origin.translation().isApprox(Eigen::Vector3d(-2.5, -3.25, -4.125)));
  EXPECT_TRUE(hasNotice(p, "vertex mean (2.5, 3.25, 4.125)"));
  // The start: (-2.5, -3.25, -4.125), turned pi/2 about z. By hand, the
  // mesh vertex (2, 3, 4) is at start + Rz(pi/2) (-0.5, -0.25, -0.125)
  // = (-2.25, -3.75, -4.25).
  std::vector<Eigen::Isometry3d> poses;
  p.scene->linkPoses(p.start, poses);
  const Eigen::Vector3d v = poses[0] * g.origin * Eigen::Vector3d(2.0, 3.0, 4.0);
  EXPECT_LT((v - Eigen::Vector3d(-2.25, -3.75, -4.25)).norm(), 1e-9) << v.transpose();
}

TEST_F(CfgGeometry, ZUpColladaIsTurnedToYUpAsAssimpAndOmplAppDo) {
  // z_up_box.dae stores x in [0, 1], y in [0, 2], z in [0, 3]. Turned to
  // Y-up, (x, y, z) -> (x, z, -y): x in [0, 1], y in [0, 3], z in [-2, 0].
  const std::string file = kData + "z_up_box.dae";
  expectBounds(loadMesh(file), {0, 0, 0}, {1, 2, 3});
  expectBounds(loadMesh(file, Eigen::Vector3d::Ones(), {MeshLoadOptions::UpAxis::Honour}),
               {0, 0, -2}, {1, 3, 0});
  EXPECT_LT((qmp::collision::omplAppRobotCenter(file) - Eigen::Vector3d(0.5, 1.5, -1.0)).norm(),
            1e-6);
  // Centred and 2 high, the robot clears block.stl (top at z = 0.5) from
  // z = 1.5 up: 1.6 is free, 1.4 is not (it would be free up to 2.0 if
  // the up axis were ignored, 3 high).
  EXPECT_TRUE(qmp::collision::upAxisRotation(file).isApprox(
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix()));
  EXPECT_TRUE(qmp::collision::upAxisRotation(kData + "y_up_box.dae").isIdentity());
  EXPECT_TRUE(qmp::collision::upAxisRotation(kData + "block.stl").isIdentity());
  // The robot's link frame carries the turn, so that whatever draws the
  // link (qmp view) sees what the checker sees.
  const qp::Problem robot = qp::loadProblemFile(kData + "z_up_robot.cfg");
  const auto& g = robot.scene->model->links[0].collision.at(0);
  // The corner (1, 2, 3) as stored turns to (1, 3, -2), then less the
  // centre (0.5, 1.5, -1).
  const Eigen::Vector3d corner = g.origin * Eigen::Vector3d(1, 2, 3);
  EXPECT_LT((corner - Eigen::Vector3d(0.5, 1.5, -1.0)).norm(), 1e-9) << corner.transpose();
  EXPECT_HAS(buildError(writeCfg("z_up_box.dae", "block.stl", 0, 0, 1.4)), "in collision");
  // The world is read the same way.
  const qp::Problem world = qp::loadProblemFile(writeCfg("block.stl", "z_up_box.dae", 0, 0, 3));
  EXPECT_LT((world.scene->world->bounds().lower - Eigen::Vector3d(0, 0, -2)).norm(), 1e-6);
  EXPECT_LT((world.scene->world->bounds().upper - Eigen::Vector3d(1, 3, 0)).norm(), 1e-6);
}

TEST_F(CfgGeometry, YUpColladaIsReadAsStored) {
  const std::string file = kData + "y_up_box.dae";
  expectBounds(loadMesh(file), {0, 0, 0}, {1, 2, 3});
  expectBounds(loadMesh(file, Eigen::Vector3d::Ones(), {MeshLoadOptions::UpAxis::Honour}),
               {0, 0, 0}, {1, 2, 3});
  // 3 high, centred: clear of the block from z = 2.0 up.
  EXPECT_NO_THROW(qp::loadProblemFile(kData + "y_up_robot.cfg"));
  EXPECT_HAS(buildError(writeCfg("y_up_box.dae", "block.stl", 0, 0, 1.9)), "in collision");
}

TEST_F(CfgGeometry, RepeatedPlannerAndBenchmarkKeysAreAcceptedWithNotes) {
  const qp::ProblemSpec spec = qp::loadProblemCfg(kData + "repeated_keys.cfg");
  ASSERT_TRUE(spec.benchmark.has_value());
  EXPECT_EQ(spec.benchmark->timeLimit, 7.0);  // the last of two
  EXPECT_EQ(spec.benchmark->runCount, 2u);
  EXPECT_EQ(spec.benchmark->planners, std::vector<std::string>{"rrtconnect"});
  const auto has = [&](const std::string& part) {
    return std::any_of(spec.notices.begin(), spec.notices.end(),
                       [&](const std::string& n) { return n.find(part) != std::string::npos; });
  };
  EXPECT_TRUE(has("key 'time_limit' repeated in [benchmark]"));
  EXPECT_TRUE(has("unknown planner 'aps' in [planner] ignored"));
  EXPECT_TRUE(has("planner parameter 'aps.name' in [planner] ignored"));
  EXPECT_TRUE(has("planner 'rrtconnect' repeated in [planner]"));
}

TEST_F(CfgGeometry, RepeatedProblemKeysStayAnError) {
  const std::string path = writeCfg("offset_box.stl", "", 0, 0, 0, "start.x=1\n");
  EXPECT_HAS(buildError(path), "key 'start.x' appears twice in its section");
}

TEST_F(CfgGeometry, AWorldOutsideTheRobotsBoundsGetsANote) {
  const qp::Problem p = qp::loadProblemFile(writeCfg("offset_box.stl", "far_block.stl", 0, 0, 0));
  EXPECT_TRUE(hasNotice(p, "does not overlap the robot's bounds")) << p.notices.size();
  const qp::Problem inside = qp::loadProblemFile(kData + "offset_robot.cfg");
  EXPECT_FALSE(hasNotice(inside, "does not overlap"));
}

TEST_F(CfgGeometry, AWallThinnerThanTheOldCfgStepIsNeverTunnelled) {
  // The thickness estimates see the 2 m cube and the 10 m block, not the
  // fins and the small wall (0.01 each): the motion resolution is 2 m, and
  // the old .cfg certificate step (a tenth of it, 0.2 m) exceeded the
  // 0.02 m that fin and wall span together, so states 0.2 m apart could
  // straddle the wall. The step from the geometry is at most 2 mm.
  const qp::Problem p = qp::loadProblemFile(kData + "thin_wall.cfg");
  ASSERT_GT(p.levels.back().resolution / 10.0, 0.02);
  og::PathGeometric straight(p.full(), p.startState().get(), p.goalState().get());
  const qp::Certificate cert = p.certify(straight);
  EXPECT_FALSE(cert.valid);
  EXPECT_LE(cert.resolution, 0.002);
  EXPECT_GT(cert.checks, 400u);  // 1.03 m at 2 mm
}

TEST_F(CfgGeometry, AWorldNotInMetresIsCertifiedAtTheSameFractionOfTheRobotsSize) {
  // big_floor.stl is 300 units wide; the robot (box_robot.dae, half sides
  // 0.75, 0.3, 0.3) reaches 0.8617 from its origin: size 1.7234, step
  // 0.002 of it.
  const qp::Problem p = qp::loadProblemFile(writeCfg("box_robot.dae", "big_floor.stl", 0, 0, 0));
  EXPECT_TRUE(hasNotice(p, "not taken as metres"));
  og::PathGeometric straight(p.full(), p.startState().get(), p.goalState().get());
  const qp::Certificate cert = p.certify(straight);
  EXPECT_NEAR(cert.resolution, 0.002 * 2.0 * std::sqrt(0.75 * 0.75 + 2 * 0.3 * 0.3), 1e-6);
}

TEST_F(CfgGeometry, AWorldInMetresIsCertifiedAtTwoMillimetres) {
  const qp::Problem p = qp::loadProblemFile(kData + "offset_robot.cfg");
  og::PathGeometric straight(p.full(), p.startState().get(), p.goalState().get());
  EXPECT_NEAR(p.certify(straight).resolution, 0.002, 1e-12);
  EXPECT_FALSE(hasNotice(p, "not taken as metres"));
}
