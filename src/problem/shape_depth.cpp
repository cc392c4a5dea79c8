#include "shape_depth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "qmp/collision/mesh.h"

namespace qmp::problem::detail {
namespace {

using Eigen::Vector3d;

double pointTriangleDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                             const Vector3d& c) {
  // Closest point by regions (Ericson, Real-Time Collision Detection 5.1.5).
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

bool rayHitsTriangle(const Vector3d& o, const Vector3d& d, const Vector3d& a, const Vector3d& b,
                     const Vector3d& c) {
  const Vector3d e1 = b - a, e2 = c - a;
  const Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return false;
  const double inv = 1.0 / det;
  const Vector3d s = o - a;
  const double u = inv * s.dot(h);
  if (u < 0 || u > 1) return false;
  const Vector3d q = s.cross(e1);
  const double v = inv * d.dot(q);
  if (v < 0 || u + v > 1) return false;
  return inv * e2.dot(q) > 0;
}

double meshDepth(const collision::TriangleMesh& mesh, const Vector3d& p) {
  double dist = std::numeric_limits<double>::infinity();
  int hits = 0;
  // An irrational-looking direction avoids hitting edges exactly.
  const Vector3d dir = Vector3d(0.5773, 0.5812, 0.5735).normalized();
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[t[0]];
    const Vector3d& b = mesh.vertices[t[1]];
    const Vector3d& c = mesh.vertices[t[2]];
    dist = std::min(dist, pointTriangleDistance(p, a, b, c));
    hits += rayHitsTriangle(p, dir, a, b, c);
  }
  return (hits % 2 == 1) ? dist : -dist;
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
      return shape.mesh ? meshDepth(*shape.mesh, p) : -std::numeric_limits<double>::infinity();
  }
  return -std::numeric_limits<double>::infinity();
}

}  // namespace qmp::problem::detail
