#include "qmp/collision/mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>
#include <assimp/Importer.hpp>

#include "collada_guard.h"
#include "mesh_weld.h"
#include "qmp/error.h"

namespace qmp::collision {
namespace {

// A triangle counts as having area when twice its area exceeds this
// fraction of the squared bounding-box diagonal: far below any modelling
// precision, far above round-off.
constexpr double kDegenerateAreaFraction = 1e-12;

std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

// Emits every mesh referenced below `node` in the accumulated frame.
void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent,
             TriangleMesh& out) {
  const Eigen::Matrix4d frame = parent * toEigen(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector4d h = frame * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      out.vertices.push_back(h.head<3>() / h.w());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      // Triangulation leaves points and lines as 1- and 2-index faces.
      if (face.mNumIndices != 3) continue;
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                 base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    collect(scene, *node.mChildren[c], frame, out);
  }
}

void checkUsable(const TriangleMesh& mesh, const std::string& path) {
  if (mesh.triangles.empty()) {
    throw InputError("mesh '" + path + "': the file contains no triangles");
  }
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-INFINITY);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    if (!v.allFinite()) {
      throw InputError("mesh '" + path + "': a vertex coordinate is not a finite number");
    }
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
  const double diagonal2 = (upper - lower).squaredNorm();
  const double minDoubleArea = kDegenerateAreaFraction * diagonal2;
  const bool anyArea =
      diagonal2 > 0.0 &&
      std::any_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const Eigen::Vector3i& t) {
        const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
        const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
        return (b - a).cross(c - a).norm() > minDoubleArea;
      });
  if (!anyArea) {
    throw InputError("mesh '" + path +
                     "': the mesh is degenerate (every triangle has zero area, or the scale is 0)");
  }
}

const aiScene* readScene(Assimp::Importer& importer, const std::string& path, unsigned flags) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError("mesh '" + path + "': no such file");
  }
  detail::checkTriangleCount(path);
  detail::checkColladaIndexLists(path);
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError("mesh '" + path + "': cannot be read: " + oneLine(importer.GetErrorString()));
  }
  return scene;
}

}  // namespace

Eigen::Matrix3d upAxisRotation(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".dae") return Eigen::Matrix3d::Identity();
  Eigen::Matrix4d root[2];
  for (int honour = 0; honour < 2; ++honour) {
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, honour == 0);
    root[honour] = toEigen(readScene(importer, path, 0)->mRootNode->mTransformation);
  }
  const Eigen::Matrix3d turn =
      root[1].topLeftCorner<3, 3>() * root[0].topLeftCorner<3, 3>().inverse();
  // Only a turn (the unit scale cancels); round off what the float
  // matrices leave.
  return turn.unaryExpr([](double x) { return std::abs(x) < 1e-6 ? 0.0 : x; });
}

Eigen::Vector3d omplAppRobotCenter(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene =
      readScene(importer, path,
                aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                    aiProcess_SortByPType | aiProcess_OptimizeGraph);
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), mesh);
  if (mesh.vertices.empty()) throw InputError("mesh '" + path + "': the file contains no vertices");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices) sum += v;
  return sum / static_cast<double>(mesh.vertices.size());
}

TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale,
                      const MeshLoadOptions& options) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION,
                           options.upAxis == MeshLoadOptions::UpAxis::Ignore);
  // No aiProcess_SortByPType: collect() drops points and lines itself, and
  // that step fails a file with no triangles ("No meshes remaining") before
  // checkUsable can say so.
  // No aiProcess_JoinIdenticalVertices either: weldIdenticalVertices does
  // it in linear time.
  const aiScene* scene = readScene(importer, path, aiProcess_Triangulate);
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), mesh);
  detail::checkTriangleCount(path, mesh.triangles.size());
  detail::weldIdenticalVertices(mesh);
  for (Eigen::Vector3d& v : mesh.vertices) v = v.cwiseProduct(scale);
  checkUsable(mesh, path);
  return mesh;
}

std::shared_ptr<const TriangleMesh> MeshCache::load(const std::string& path,
                                                    const Eigen::Vector3d& scale) {
  const Key key{path, {scale.x(), scale.y(), scale.z()}};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = meshes_.find(key);
    if (it != meshes_.end()) return it->second;
  }
  // Loading happens outside the lock so that one slow file does not block
  // other threads; if two threads race on one key, the first insert wins.
  auto mesh = std::make_shared<const TriangleMesh>(loadMesh(path, scale, options_));
  std::lock_guard<std::mutex> lock(mutex_);
  return meshes_.emplace(key, std::move(mesh)).first->second;
}

std::size_t MeshCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return meshes_.size();
}

}  // namespace qmp::collision
