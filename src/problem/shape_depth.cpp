#include "shape_depth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

#include "auto_levels_solid.h"
#include "qmp/collision/mesh.h"

namespace qmp::problem::detail {
namespace {

using Eigen::Vector3d;

/// The mesh as a solid (auto_levels_solid.h), cleaned once per mesh: the
/// nesting check asks about the same few meshes many times.
double meshDepth(const std::shared_ptr<const collision::TriangleMesh>& mesh, const Vector3d& p) {
  static std::mutex mutex;
  static std::map<
      const collision::TriangleMesh*,
      std::pair<std::weak_ptr<const collision::TriangleMesh>, std::shared_ptr<const SolidMesh>>>
      solids;
  std::shared_ptr<const SolidMesh> solid;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto it = solids.begin(); it != solids.end();) {
      it = it->second.first.expired() ? solids.erase(it) : std::next(it);
    }
    auto it = solids.find(mesh.get());
    if (it != solids.end()) solid = it->second.second;
  }
  if (!solid) {
    solid = std::make_shared<const SolidMesh>(makeSolid(*mesh));
    std::lock_guard<std::mutex> lock(mutex);
    solids[mesh.get()] = {mesh, solid};
  }
  return solidDepth(*solid, p);
}

}  // namespace

double depthInShape(const collision::Shape& shape, const Vector3d& p) {
  using Kind = robot::Geometry::Kind;
  switch (shape.kind) {
    case Kind::Box: {
      const Vector3d h = shape.size / 2.0;
      const Vector3d q = p.cwiseAbs() - h;
      if ((q.array() <= 0).all()) return -q.maxCoeff();
      return -q.cwiseMax(0.0).norm();
    }
    case Kind::Sphere:
      return shape.size[0] - p.norm();
    case Kind::Cylinder: {
      const double radial = shape.size[0] - std::hypot(p.x(), p.y());
      const double axial = shape.size[1] / 2.0 - std::abs(p.z());
      if (radial >= 0 && axial >= 0) return std::min(radial, axial);
      return -std::hypot(std::min(radial, 0.0), std::min(axial, 0.0));
    }
    case Kind::Mesh:
      return shape.mesh ? meshDepth(shape.mesh, p) : -std::numeric_limits<double>::infinity();
  }
  return -std::numeric_limits<double>::infinity();
}

}  // namespace qmp::problem::detail
