#include "qmp/collision/geometry.h"

#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/narrowphase/collision.h>

#include "qmp/error.h"
#include "ray_tree.h"

namespace qmp::collision {
namespace {

// Estimation constants of thinnestMeshPart (see its doxygen).
namespace thickness {
constexpr std::size_t kMaxRays = 256;
constexpr double kPercentile = 0.1;
// Relative to the bounding-box diagonal: below this a mesh is flat and a
// ray hit is the ray's own start.
constexpr double kFlatFraction = 1e-9;
// Relative to the bounding-box volume: below this the signed volume says
// nothing about orientation (an open or inconsistently wound mesh).
constexpr double kVolumeFraction = 1e-6;
// Above this many triangles the rays go through a RayTree (the same
// answers; a scan of every triangle per ray took 1.7 s on a million).
constexpr std::size_t kScanTriangles = 4096;
}  // namespace thickness

std::array<Eigen::Vector3d, 8> boxCorners(const Eigen::Vector3d& sides,
                                          const Eigen::Isometry3d& pose) {
  std::array<Eigen::Vector3d, 8> corners;
  const Eigen::Vector3d h = 0.5 * sides;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                (i & 4) ? h.z() : -h.z());
    corners[static_cast<std::size_t>(i)] = pose * local;
  }
  return corners;
}

double distanceToLine(const Eigen::Vector3d& x, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& direction) {
  const Eigen::Vector3d v = x - point;
  return (v - v.dot(direction) * direction).norm();
}

// Upper bound of a convex, 1-Lipschitz function f of position (distance to
// a point or a line) over a shape: exact at vertices for polytopes, and the
// value at the centre plus the radius for round parts.
template <class F>
double maxOverShape(const Shape& shape, const Eigen::Isometry3d& pose, F&& f) {
  double best = 0.0;
  switch (shape.kind) {
    case robot::Geometry::Kind::Box:
      for (const Eigen::Vector3d& c : boxCorners(shape.size, pose)) best = std::max(best, f(c));
      break;
    case robot::Geometry::Kind::Sphere:
      best = f(pose.translation()) + shape.size[0];
      break;
    case robot::Geometry::Kind::Cylinder: {
      const Eigen::Vector3d half(0.0, 0.0, 0.5 * shape.size[1]);
      best = std::max(f(pose * half), f(pose * (-half))) + shape.size[0];
      break;
    }
    case robot::Geometry::Kind::Mesh:
      for (const Eigen::Vector3d& v : shape.mesh->vertices) best = std::max(best, f(pose * v));
      break;
  }
  return best;
}

void checkPositive(double value, const std::string& owner, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(owner + ": " + what + " must be a positive number");
  }
}

}  // namespace

Shape makeBox(const Eigen::Vector3d& sides) {
  Shape s;
  s.kind = robot::Geometry::Kind::Box;
  s.size = sides;
  auto box = std::make_shared<fcl::Boxd>(sides);
  box->computeLocalAABB();
  s.geometry = std::move(box);
  s.localHalfExtent = 0.5 * sides;
  s.thinnest = sides.minCoeff();
  return s;
}

Shape makeSphere(double radius) {
  Shape s;
  s.kind = robot::Geometry::Kind::Sphere;
  s.size = Eigen::Vector3d(radius, 0.0, 0.0);
  auto sphere = std::make_shared<fcl::Sphered>(radius);
  sphere->computeLocalAABB();
  s.geometry = std::move(sphere);
  s.localHalfExtent = Eigen::Vector3d::Constant(radius);
  s.thinnest = 2.0 * radius;
  return s;
}

Shape makeCylinder(double radius, double length) {
  Shape s;
  s.kind = robot::Geometry::Kind::Cylinder;
  s.size = Eigen::Vector3d(radius, length, 0.0);
  auto cylinder = std::make_shared<fcl::Cylinderd>(radius, length);
  cylinder->computeLocalAABB();
  s.geometry = std::move(cylinder);
  s.localHalfExtent = Eigen::Vector3d(radius, radius, 0.5 * length);
  s.thinnest = std::min(2.0 * radius, length);
  return s;
}

Shape makeMesh(std::shared_ptr<const TriangleMesh> mesh) {
  Shape s;
  s.kind = robot::Geometry::Kind::Mesh;
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBd>>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh->triangles.size());
  for (const Eigen::Vector3i& t : mesh->triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  }
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(mesh->vertices.size()));
  bvh->addSubModel(mesh->vertices, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();

  Eigen::Vector3d lower = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-INFINITY);
  for (const Eigen::Vector3d& v : mesh->vertices) {
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
  s.localCenter = 0.5 * (lower + upper);
  s.localHalfExtent = 0.5 * (upper - lower);
  const double obbSide = 2.0 * bvh->getBV(0).bv.extent.minCoeff();
  s.thinnest = thinnestMeshPart(*mesh, obbSide);
  s.geometry = std::move(bvh);
  s.mesh = std::move(mesh);
  return s;
}

double thinnestMeshPart(const TriangleMesh& mesh, double obbSmallestSide) {
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-INFINITY);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
  const Eigen::Vector3d extent = upper - lower;
  const double eps = thickness::kFlatFraction * extent.norm();
  if (!(obbSmallestSide > eps) || !(extent.minCoeff() > eps)) return 0.0;

  auto corner = [&](const Eigen::Vector3i& t, int k) -> const Eigen::Vector3d& {
    return mesh.vertices[static_cast<std::size_t>(t[k])];
  };
  double volume6 = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    volume6 += corner(t, 0).dot(corner(t, 1).cross(corner(t, 2)));
  }
  const double boxVolume = extent.prod();
  const double orientation = std::abs(volume6 / 6.0) > thickness::kVolumeFraction * boxVolume
                                 ? (volume6 > 0.0 ? 1.0 : -1.0)
                                 : 0.0;

  const std::size_t n = mesh.triangles.size();
  const std::size_t rays = std::min(n, thickness::kMaxRays);
  std::unique_ptr<detail::RayTree> tree;
  if (n > thickness::kScanTriangles) tree = std::make_unique<detail::RayTree>(mesh);
  std::vector<double> depths;
  depths.reserve(rays);
  for (std::size_t k = 0; k < rays; ++k) {
    const std::size_t i = k * n / rays;
    const Eigen::Vector3i& t = mesh.triangles[i];
    const Eigen::Vector3d normal = (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0));
    if (normal.norm() <= 0.0) continue;
    const Eigen::Vector3d centroid = (corner(t, 0) + corner(t, 1) + corner(t, 2)) / 3.0;
    const Eigen::Vector3d inward = -normal.normalized() * (orientation != 0.0 ? orientation : 1.0);
    double nearest = INFINITY;
    for (const double side : {1.0, -1.0}) {
      if (side < 0.0 && orientation != 0.0) break;
      const Eigen::Vector3d dir = side * inward;
      if (tree) {
        nearest = std::min(nearest, tree->nearest(centroid, dir, eps, i));
        continue;
      }
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const Eigen::Vector3i& u = mesh.triangles[j];
        const double d =
            detail::rayTriangle(centroid, dir, corner(u, 0), corner(u, 1), corner(u, 2));
        if (d > eps && d < nearest) nearest = d;
      }
    }
    if (std::isfinite(nearest)) depths.push_back(nearest);
  }
  if (depths.empty()) return obbSmallestSide;
  const std::size_t at =
      static_cast<std::size_t>(thickness::kPercentile * static_cast<double>(depths.size() - 1));
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(at), depths.end());
  return std::min(obbSmallestSide, depths[at]);
}

Aabb worldAabb(const Shape& shape, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d center = pose * shape.localCenter;
  const Eigen::Vector3d half = pose.linear().cwiseAbs() * shape.localHalfExtent;
  Aabb box;
  box.lower = center - half;
  box.upper = center + half;
  return box;
}

bool intersects(const Shape& a, const Eigen::Isometry3d& poseA, const Shape& b,
                const Eigen::Isometry3d& poseB) {
  fcl::CollisionRequestd request;  // one contact, no contact details: a yes/no answer
  fcl::CollisionResultd result;
  fcl::collide(a.geometry.get(), poseA, b.geometry.get(), poseB, request, result);
  return result.isCollision();
}

double maxDistanceToPoint(const Shape& shape, const Eigen::Isometry3d& pose,
                          const Eigen::Vector3d& point) {
  return maxOverShape(shape, pose, [&](const Eigen::Vector3d& x) { return (x - point).norm(); });
}

double maxDistanceToLine(const Shape& shape, const Eigen::Isometry3d& pose,
                         const Eigen::Vector3d& point, const Eigen::Vector3d& direction) {
  return maxOverShape(
      shape, pose, [&](const Eigen::Vector3d& x) { return distanceToLine(x, point, direction); });
}

ShapeFactory::ShapeFactory(std::shared_ptr<MeshCache> meshes)
    : meshes_(meshes ? std::move(meshes) : std::make_shared<MeshCache>()) {}

Shape ShapeFactory::make(const robot::Geometry& g, const std::string& owner) {
  switch (g.kind) {
    case robot::Geometry::Kind::Box:
      checkPositive(g.size.x(), owner, "box size x");
      checkPositive(g.size.y(), owner, "box size y");
      checkPositive(g.size.z(), owner, "box size z");
      return makeBox(g.size);
    case robot::Geometry::Kind::Sphere:
      checkPositive(g.size[0], owner, "sphere radius");
      return makeSphere(g.size[0]);
    case robot::Geometry::Kind::Cylinder:
      checkPositive(g.size[0], owner, "cylinder radius");
      checkPositive(g.size[1], owner, "cylinder length");
      return makeCylinder(g.size[0], g.size[1]);
    case robot::Geometry::Kind::Mesh:
      break;
  }
  const auto key =
      std::make_pair(g.meshPath, std::array<double, 3>{g.scale.x(), g.scale.y(), g.scale.z()});
  auto it = meshShapes_.find(key);
  if (it != meshShapes_.end()) return it->second;
  std::shared_ptr<const TriangleMesh> mesh;
  try {
    mesh = meshes_->load(g.meshPath, g.scale);
  } catch (const InputError& e) {
    throw InputError(owner + ": " + e.what());
  }
  Shape shape = makeMesh(std::move(mesh));
  meshShapes_.emplace(key, shape);
  return shape;
}

}  // namespace qmp::collision
