#include "qmp/collision/mesh.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "qmp/error.h"

namespace {

using qmp::collision::loadMesh;
using qmp::collision::MeshCache;
using qmp::collision::TriangleMesh;
using qmp::collision::test::dataPath;

struct Bounds {
  Eigen::Vector3d lower, upper;
};

Bounds boundsOf(const TriangleMesh& mesh) {
  Bounds b{Eigen::Vector3d::Constant(1e300), Eigen::Vector3d::Constant(-1e300)};
  for (const Eigen::Vector3d& v : mesh.vertices) {
    b.lower = b.lower.cwiseMin(v);
    b.upper = b.upper.cwiseMax(v);
  }
  return b;
}

void expectBounds(const TriangleMesh& mesh, const Eigen::Vector3d& lower,
                  const Eigen::Vector3d& upper) {
  const Bounds b = boundsOf(mesh);
  EXPECT_TRUE(b.lower.isApprox(lower, 1e-6)) << b.lower.transpose();
  EXPECT_TRUE(b.upper.isApprox(upper, 1e-6)) << b.upper.transpose();
}

// The message of the InputError that `load` throws ("" if none).
template <class F>
std::string inputErrorOf(F&& load) {
  try {
    load();
  } catch (const qmp::InputError& e) {
    return e.what();
  }
  return "";
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LoadMesh, ReadsAnAsciiStlCubeAndAppliesThePerAxisScale) {
  const TriangleMesh mesh = loadMesh(dataPath("cube.stl"), Eigen::Vector3d(2.0, 1.0, 0.5));
  EXPECT_EQ(mesh.triangles.size(), 12u);
  expectBounds(mesh, {-1.0, -0.5, -0.25}, {1.0, 0.5, 0.25});
}

TEST(LoadMesh, TriangulatesTheQuadsOfAnObjFile) {
  const TriangleMesh mesh = loadMesh(dataPath("box_quads.obj"));
  EXPECT_EQ(mesh.triangles.size(), 12u);
  expectBounds(mesh, {9.5, -1.0, -1.5}, {10.5, 1.0, 1.5});
}

TEST(LoadMesh, AppliesNestedColladaNodeTransformsAndIgnoresTheUpAxis) {
  // Outer node: scale 0.5 and x = 2; inner node: z = 2 (so 1 after the
  // scale). A Z_UP file rotated into Y-up would instead put the cube at y = 1.
  const TriangleMesh mesh = loadMesh(dataPath("cube_node_transform.dae"));
  EXPECT_EQ(mesh.triangles.size(), 12u);
  expectBounds(mesh, {1.75, -0.25, 0.75}, {2.25, 0.25, 1.25});
}

TEST(LoadMesh, HonoursTheColladaUnitBeforeTheScale) {
  std::string text = readText(dataPath("cube_node_transform.dae"));
  const std::string metre = "meter=\"1\"";
  text.replace(text.find(metre), metre.size(), "meter=\"0.01\"");
  const std::string path = writeTemp("cube_centimetres.dae", text);
  // Centimetres, scaled back by 100 (what the KUKA LWR URDF does).
  expectBounds(loadMesh(path, Eigen::Vector3d::Constant(100.0)), {1.75, -0.25, 0.75},
               {2.25, 0.25, 1.25});
  expectBounds(loadMesh(path), {0.0175, -0.0025, 0.0075}, {0.0225, 0.0025, 0.0125});
}

TEST(LoadMesh, NamesAMissingFile) {
  const std::string path = dataPath("no_such_mesh.stl");
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
}

TEST(LoadMesh, ReportsAssimpsErrorForAnUnparseableFile) {
  const std::string path = dataPath("broken.dae");
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("cannot be read"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(LoadMesh, RefusesAColladaIndexListWithATokenThatIsNotANumber) {
  // assimp's COLLADA reader never returns on such a list: refused before it.
  const std::string path = std::string(QMP_SOURCE_DIR) + "/fuzz/known/collada_index_token_hang.dae";
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("<p> on line"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(LoadMesh, RejectsAFileWithoutTriangles) {
  const std::string path = dataPath("no_triangles.obj");
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(LoadMesh, RejectsAMeshWhoseTrianglesAllHaveZeroArea) {
  const std::string path = dataPath("degenerate.obj");
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("degenerate"), std::string::npos) << message;
}

TEST(LoadMesh, RejectsAZeroScaleAsDegenerate) {
  const std::string path = dataPath("cube.stl");
  const std::string message = inputErrorOf([&] { loadMesh(path, Eigen::Vector3d::Zero()); });
  EXPECT_NE(message.find("degenerate"), std::string::npos) << message;
}

TEST(LoadMesh, AcceptsAFlatMeshSinceSomeTrianglesKeepTheirArea) {
  const TriangleMesh mesh = loadMesh(dataPath("cube.stl"), Eigen::Vector3d(1.0, 1.0, 0.0));
  EXPECT_EQ(mesh.triangles.size(), 12u);
}

TEST(LoadMesh, SaysThatAnObjWithOnlyVerticesAndALineHasNoTriangles) {
  const std::string path = dataPath("no_triangles.obj");
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_EQ(message, "mesh '" + path + "': the file contains no triangles");
}

TEST(LoadMesh, SaysThatAnStlSolidWithoutFacetsHasNoTriangles) {
  const std::string path =
      writeTemp("qmp_mesh_test_no_facets.stl", "solid empty\nendsolid empty\n");
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_EQ(message, "mesh '" + path + "': the file contains no triangles");
}

TEST(LoadMesh, NamesAnEmptyFile) {
  const std::string path = writeTemp("qmp_mesh_test_empty.stl", "");
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_NE(message.find("mesh '" + path + "': cannot be read"), std::string::npos) << message;
  EXPECT_NE(message.find("empty"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(LoadMesh, ReportsAssimpsErrorForAMalformedStl) {
  const std::string path = writeTemp("qmp_mesh_test_malformed.stl", "this is not a mesh\n");
  const std::string message = inputErrorOf([&] { loadMesh(path); });
  EXPECT_NE(message.find("mesh '" + path + "': cannot be read: "), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(MeshCache, LoadsEachFileAndScaleOnce) {
  MeshCache cache;
  const auto a = cache.load(dataPath("cube.stl"), Eigen::Vector3d::Ones());
  const auto b = cache.load(dataPath("cube.stl"), Eigen::Vector3d::Ones());
  const auto c = cache.load(dataPath("cube.stl"), Eigen::Vector3d::Constant(2.0));
  EXPECT_EQ(a.get(), b.get());
  EXPECT_NE(a.get(), c.get());
  EXPECT_EQ(cache.size(), 2u);
}

TEST(MeshCache, CachesNothingWhenALoadFails) {
  MeshCache cache;
  EXPECT_THROW(cache.load(dataPath("degenerate.obj")), qmp::InputError);
  EXPECT_EQ(cache.size(), 0u);
}

}  // namespace
