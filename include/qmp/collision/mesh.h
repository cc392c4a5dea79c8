/// @file
/// @brief Triangle meshes read from STL, OBJ and COLLADA files (with assimp).
///
/// How a file becomes a mesh, and why:
/// - The scene graph is walked by hand from the root, multiplying each
///   node's transformation onto its parent's, and every mesh a node
///   references is emitted in that accumulated frame (a mesh instanced by
///   two nodes appears twice). This is what aiProcess_PreTransformVertices
///   would do, but doing it here keeps double precision, keeps the
///   per-instance placement explicit, and avoids that step's special cases
///   (its hierarchy and animation options).
/// - COLLADA `<unit meter="...">` is honoured: assimp folds it into the root
///   node's transformation, and the walk applies it like any node. So a file
///   that declares centimetres gives coordinates x 0.01. The KUKA LWR visual
///   DAEs declare centimetres but store metres, and their URDF compensates
///   with scale 100: unit and scale cancel and the result is in metres, which
///   is what the URDF's author meant for a unit-honouring loader.
/// - COLLADA `<up_axis>`: MeshLoadOptions::upAxis says. UpAxis::Ignore
///   (the default; AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION) keeps the
///   coordinates as stored, which is how URDF meshes are meant (the link
///   frame, as RViz and MoveIt show them). UpAxis::Honour is assimp's default
///   and what OMPL.app does for .cfg problems: a Z_UP file is turned into
///   Y-up, (x, y, z) -> (x, z, -y), a rotation of -90 degrees about x; an
///   X_UP file (x, y, z) -> (-y, x, z); Y_UP is unchanged.
/// - The URDF scale is applied per axis after the node transforms.
/// - Faces are triangulated; points and lines are dropped.
/// - Vertices at exactly the same position are merged (in linear time; not
///   by assimp's JoinIdenticalVertices, which took 4 s on a million
///   triangles).
/// - A file of more than 500,000 triangles is refused (InputError naming
///   the file and the count; a binary STL before it is read).
///
/// Errors are qmp::InputError with one line naming the file: a missing file,
/// a file assimp cannot parse (with assimp's error text), a mesh with no
/// triangles, or a degenerate mesh (every triangle of zero area, which
/// includes all vertices on one point or one line).
#pragma once

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace qmp::collision {

/// An indexed triangle soup, in the file's frame after node transforms,
/// units and scale.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices
};

/// How a file's declared orientation is treated (see the file comment).
struct MeshLoadOptions {
  enum class UpAxis { Ignore, Honour };
  UpAxis upAxis{UpAxis::Ignore};

  bool operator<(const MeshLoadOptions& o) const { return upAxis < o.upAxis; }
};

/// Reads `path` (STL, OBJ, DAE or any format assimp knows), see the file
/// comment for the conventions. @throws qmp::InputError naming the file.
TriangleMesh loadMesh(const std::string& path,
                      const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                      const MeshLoadOptions& options = {});

/// The rotation that UpAxis::Honour applies to the file at `path` (COLLADA's
/// up axis turned to Y-up; the identity for other formats), so that a
/// caller can load a mesh as stored and turn it itself, as the .cfg robot
/// does in its link frame (so that whatever draws the link sees the turn).
/// @throws qmp::InputError naming the file.
Eigen::Matrix3d upAxisRotation(const std::string& path);

/// The point OMPL.app puts at a robot's origin (RigidBodyGeometry's robot
/// centre): the mean of the vertices of the file as OMPL.app imports it
/// (assimp's up axis honoured; its GenNormals, Triangulate,
/// JoinIdenticalVertices, SortByPType and OptimizeGraph steps, so that a
/// vertex counts once per distinct normal), after node transforms.
/// @throws qmp::InputError naming the file.
Eigen::Vector3d omplAppRobotCenter(const std::string& path);

/// Loads each (path, scale) once, so that a robot that reuses a mesh on many
/// links (Baxter: 20 references to 11 files) reads it once. The loaded
/// meshes are immutable and shared. Safe to call from several threads.
class MeshCache {
 public:
  /// Every mesh of this cache is loaded with `options`.
  explicit MeshCache(MeshLoadOptions options = {}) : options_(options) {}
  const MeshLoadOptions& options() const { return options_; }

  /// The mesh of `path` at `scale`, loaded on first use.
  /// @throws qmp::InputError as loadMesh does (nothing is cached then).
  std::shared_ptr<const TriangleMesh> load(const std::string& path,
                                           const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());
  /// Number of distinct (path, scale) entries loaded so far.
  std::size_t size() const;

 private:
  using Key = std::pair<std::string, std::array<double, 3>>;
  MeshLoadOptions options_;
  mutable std::mutex mutex_;
  std::map<Key, std::shared_ptr<const TriangleMesh>> meshes_;
};

}  // namespace qmp::collision
