// The private helpers of large-mesh loading: the ray tree answers what a scan
// of every triangle answers; vertex welding; the triangle limit.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include "../../src/collision/mesh_weld.h"
#include "../../src/collision/ray_tree.h"
#include "qmp/error.h"

namespace {

using qmp::collision::TriangleMesh;
namespace detail = qmp::collision::detail;

Eigen::Vector3d randomPoint(ompl::RNG& rng) {
  return {rng.uniformReal(0.0, 1.0), rng.uniformReal(0.0, 1.0), rng.uniformReal(0.0, 1.0)};
}

TEST(RayTree, GivesTheNearestHitOfAScanOfEveryTriangle) {
  ompl::RNG rng(3);
  TriangleMesh mesh;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d c = randomPoint(rng);
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(c + 0.1 * randomPoint(rng));
    mesh.triangles.emplace_back(3 * i, 3 * i + 1, 3 * i + 2);
  }
  const detail::RayTree tree(mesh);
  int hits = 0;
  for (int r = 0; r < 400; ++r) {
    const Eigen::Vector3d origin = randomPoint(rng);
    const Eigen::Vector3d dir = (randomPoint(rng) - Eigen::Vector3d::Constant(0.5)).normalized();
    const std::size_t skip = static_cast<std::size_t>(r) * 7;
    double scan = INFINITY;
    for (std::size_t j = 0; j < mesh.triangles.size(); ++j) {
      if (j == skip) continue;
      const Eigen::Vector3i& t = mesh.triangles[j];
      const double d = detail::rayTriangle(origin, dir, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                           mesh.vertices[t[2]]);
      if (d > 1e-9 && d < scan) scan = d;
    }
    EXPECT_EQ(tree.nearest(origin, dir, 1e-9, skip), scan) << "ray " << r;
    hits += std::isfinite(scan) ? 1 : 0;
  }
  EXPECT_GT(hits, 100) << "the rays are meant to hit something";
  EXPECT_LT(hits, 400) << "and to miss sometimes";
}

TEST(MeshWeld, MergesVerticesAtTheSamePositionAndRenumbersTheTriangles) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {-0.0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  detail::weldIdenticalVertices(mesh);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles[1], Eigen::Vector3i(1, 3, 2));
  EXPECT_EQ(mesh.vertices[3], Eigen::Vector3d(1, 1, 0));
}

TEST(MeshLimit, AMeshOverTheLimitIsRefusedNamingTheFileAndTheCount) {
  try {
    detail::checkTriangleCount("big.obj", detail::kMaxMeshTriangles + 1);
    FAIL() << "no error";
  } catch (const qmp::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "mesh 'big.obj': 500001 triangles, more than the 500000 a mesh may have");
  }
  EXPECT_NO_THROW(detail::checkTriangleCount("big.obj", detail::kMaxMeshTriangles));
}

TEST(MeshLimit, ABinaryStlOverTheLimitIsRefusedFromItsHeader) {
  // A sparse file of the size its header implies: nothing but the header is
  // read.
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / "qmp_mesh_limit_test.stl";
  const std::uint32_t count = 3000000;
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(80, ' ');
    out.write(reinterpret_cast<const char*>(&count), sizeof count);
  }
  fs::resize_file(path, 84 + 50ull * count);
  EXPECT_THROW(detail::checkTriangleCount(path.string()), qmp::InputError);
  EXPECT_THROW(qmp::collision::loadMesh(path.string()), qmp::InputError);
  fs::remove(path);
}

}  // namespace
