// Automatic levels of a rigid body: the largest sphere found inside its
// mesh, on meshes as they come (faces stored twice, several closed parts,
// open, empty, degenerate), and the level it becomes.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "../../src/problem/auto_levels_solid.h"
#include "qmp/problem/build.h"
#include "qmp/spaces/owned_state.h"
#include "qmp/spaces/quotient_space.h"

namespace qd = qmp::problem::detail;
namespace qp = qmp::problem;
using Eigen::Vector3d;
using qmp::collision::TriangleMesh;

namespace {

const std::string kData = QMP_SOURCE_DIR "/tests/problem/data/cfg/";

/// An axis-aligned box, its 12 triangles wound outward, with its own 8
/// vertices appended to `m`.
void addBox(TriangleMesh& m, const Vector3d& lo, const Vector3d& hi) {
  const int b = static_cast<int>(m.vertices.size());
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  }
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(b + t[0], b + t[1], b + t[2]);
}

TriangleMesh box(const Vector3d& lo, const Vector3d& hi) {
  TriangleMesh m;
  addBox(m, lo, hi);
  return m;
}

}  // namespace

TEST(SolidMesh, WindingNumberIsOneInsideAndZeroOutside) {
  const qd::SolidMesh s = qd::makeSolid(box({0, 0, 0}, {2, 1, 1}));
  EXPECT_NEAR(qd::windingNumber(s, {1, 0.5, 0.5}), 1.0, 1e-9);
  EXPECT_NEAR(qd::windingNumber(s, {3, 0.5, 0.5}), 0.0, 1e-9);
  EXPECT_NEAR(qd::solidDepth(s, {1, 0.5, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(qd::solidDepth(s, {3, 0.5, 0.5}), -1.0, 1e-12);
  EXPECT_EQ(s.boundaryEdges, 0u);
}

TEST(InscribedSphere, OfABoxIsHalfItsThinnestSideAtItsCentre) {
  const qd::InscribedSphere b =
      qd::largestInscribedSphere(qd::makeSolid(box({1, 2, 3}, {5, 3, 3.5})), false);
  ASSERT_TRUE(b.found) << b.note;
  EXPECT_NEAR(b.radius, 0.25, 1e-3);
  // Any centre on the mid-plane z = 3.25, 0.25 from the other faces, is best.
  EXPECT_NEAR(b.centre.z(), 3.25, 1e-2);
  EXPECT_GE(b.centre.y(), 2.25 - 1e-3);
  EXPECT_LE(b.centre.y(), 2.75 + 1e-3);
}

TEST(InscribedSphere, SurvivesFacesStoredTwiceOncePerOrientation) {
  TriangleMesh m = box({0, 0, 0}, {2, 1, 1});
  // A second copy with its own vertices and every face reversed: ray parity
  // and a plain winding number both see nothing inside.
  TriangleMesh twice = m;
  addBox(twice, {0, 0, 0}, {2, 1, 1});
  for (std::size_t i = 12; i < 24; ++i) std::swap(twice.triangles[i][1], twice.triangles[i][2]);
  const qd::SolidMesh s = qd::makeSolid(twice);
  EXPECT_EQ(s.repeatedFaces, 12u);
  EXPECT_EQ(s.triangles.size(), 12u);
  const qd::InscribedSphere b = qd::largestInscribedSphere(s, false);
  ASSERT_TRUE(b.found) << b.note;
  EXPECT_NEAR(b.radius, 0.5, 1e-3);
  EXPECT_NE(b.note.find("12 repeated faces dropped"), std::string::npos) << b.note;
}

TEST(InscribedSphere, OfSeveralClosedPartsIsInTheThickest) {
  TriangleMesh m = box({0, 0, 0}, {1, 1, 0.2});  // a plate
  addBox(m, {3, 0, 0}, {4.6, 1.6, 1.6});         // a cube, 1.6 wide
  const qd::InscribedSphere b = qd::largestInscribedSphere(qd::makeSolid(m), false);
  ASSERT_TRUE(b.found) << b.note;
  EXPECT_NEAR(b.radius, 0.8, 2e-3);
  EXPECT_NEAR(b.centre.x(), 3.8, 2e-2);
}

TEST(InscribedSphere, OfAnOpenMeshIsStillFoundAndTheNoteSaysOpen) {
  TriangleMesh m = box({0, 0, 0}, {2, 2, 2});
  m.triangles.pop_back();  // a hole: half of one side
  const qd::SolidMesh s = qd::makeSolid(m);
  EXPECT_EQ(s.boundaryEdges, 3u);
  const qd::InscribedSphere b = qd::largestInscribedSphere(s, false);
  ASSERT_TRUE(b.found) << b.note;
  EXPECT_GT(b.radius, 0.5);
  EXPECT_NE(b.note.find("open"), std::string::npos) << b.note;
}

TEST(InscribedSphere, EmptyAndDegenerateMeshesGetANoteNotACrash) {
  const qd::InscribedSphere empty =
      qd::largestInscribedSphere(qd::makeSolid(TriangleMesh{}), false);
  EXPECT_FALSE(empty.found);
  EXPECT_NE(empty.note.find("empty or degenerate"), std::string::npos);
  TriangleMesh line;
  line.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  line.triangles = {{0, 1, 2}};
  const qd::InscribedSphere flat = qd::largestInscribedSphere(qd::makeSolid(line), false);
  EXPECT_FALSE(flat.found);
  EXPECT_NE(flat.note.find("empty or degenerate"), std::string::npos);
  // A single open square has an inside of winding number below 1/2.
  TriangleMesh square;
  square.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  const qd::InscribedSphere open = qd::largestInscribedSphere(qd::makeSolid(square), false);
  EXPECT_FALSE(open.found);
  EXPECT_NE(open.note.find("none is inside"), std::string::npos) << open.note;
}

TEST(InscribedSphere, InThePlaneHasItsCentreAtZZero) {
  const qd::InscribedSphere b =
      qd::largestInscribedSphere(qd::makeSolid(box({0, 0, -0.3}, {3, 2, 0.1})), true);
  ASSERT_TRUE(b.found) << b.note;
  EXPECT_EQ(b.centre.z(), 0.0);
  EXPECT_NEAR(b.radius, 0.1, 1e-3);  // the top face is 0.1 above the plane
}

TEST(AutoLevels, AnLShapedRobotWhoseOriginIsOutsideItGetsASphereAtABodyPoint) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  // l_robot.stl: two 1 x 1 arms; centred at its vertex mean, which lies
  // outside the L, so no sphere fits at the origin; the best fits an arm.
  qp::BuildOptions options;
  const qp::Problem p = qp::loadProblemFile(kData + "l_robot.cfg", options);
  ASSERT_EQ(p.levels.size(), 2u);
  EXPECT_EQ(p.levels[0].kind, qp::Level::Kind::Sphere);
  const auto& bundle = p.levels[1].si->getStateSpace();
  const auto& base = p.levels[0].si->getStateSpace();
  const auto* point = dynamic_cast<const qmp::spaces::BodyPointSpace*>(base.get());
  ASSERT_NE(point, nullptr);
  const Vector3d offset(point->bodyPoint()[0], point->bodyPoint()[1], point->bodyPoint()[2]);
  EXPECT_GT(offset.norm(), 0.5);
  // The projection of the start (at the origin, unturned) is the body point.
  const qmp::spaces::QuotientSpace q(bundle, base);
  qmp::spaces::OwnedState s(base);
  q.project(p.startState().get(), s.get());
  const double* v = s.get()->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  EXPECT_LT((Vector3d(v[0], v[1], v[2]) - offset).norm(), 1e-12);
  const bool noted = std::any_of(p.notices.begin(), p.notices.end(), [](const std::string& n) {
    return n.find("kept the best (its quotient map projects that body point)") != std::string::npos;
  });
  EXPECT_TRUE(noted);
  // The sphere found has radius 0.5 (an arm's half width), inflated by delta.
  const std::string& d = p.levels[0].description;
  ASSERT_EQ(d.rfind("sphere r=", 0), 0u) << d;
  EXPECT_NEAR(std::stod(d.substr(9)), 0.6, 1e-3) << d;
}
