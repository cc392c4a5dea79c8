#include "auto_levels_solid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace qmp::problem::detail {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;

constexpr double kPi = 3.14159265358979323846;
// Vertices closer than this fraction of the bounding-box diagonal are one.
constexpr double kWeldFraction = 1e-7;
// A triangle has area when twice its area exceeds this fraction of the
// squared diagonal (as collision::loadMesh decides).
constexpr double kAreaFraction = 1e-12;
// A point is inside where the winding number's magnitude is at least this:
// 1 inside a closed part, 1/2 exactly on a surface, so a margin keeps
// points on a flat open sheet outside.
constexpr double kInside = 0.6;
// How many best candidates the pattern search refines.
constexpr std::size_t kRefined = 4;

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

/// Distance along `d` from `o` to the triangle, or infinity (Moller-Trumbore).
double rayDistance(const Vector3d& o, const Vector3d& d, const Vector3d& a, const Vector3d& b,
                   const Vector3d& c) {
  const Vector3d e1 = b - a, e2 = c - a;
  const Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  const double inf = std::numeric_limits<double>::infinity();
  if (std::abs(det) < 1e-300) return inf;
  const double inv = 1.0 / det;
  const Vector3d s = o - a;
  const double u = inv * s.dot(h);
  if (u < 0 || u > 1) return inf;
  const Vector3d q = s.cross(e1);
  const double v = inv * d.dot(q);
  if (v < 0 || u + v > 1) return inf;
  const double t = inv * e2.dot(q);
  return t > 0 ? t : inf;
}

struct Candidate {
  Vector3d point;
  double depth;
};

/// Moves `c` while its depth grows: steps to the 26 (in the plane 8)
/// neighbours of a cube of side 2 step (diagonals too, so that a centre
/// held by two faces at once still moves), halved when no step helps, for
/// at most `budget` evaluations.
Candidate refine(const SolidMesh& mesh, Candidate c, double step, bool planar, int budget) {
  std::vector<Vector3d> moves;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = planar ? 0 : -1; z <= (planar ? 0 : 1); ++z) {
        if (x != 0 || y != 0 || z != 0) moves.emplace_back(x, y, z);
      }
    }
  }
  for (int evaluations = 0; evaluations < budget && step > 1e-6 * c.depth;) {
    Candidate next = c;
    for (const Vector3d& m : moves) {
      const Vector3d p = c.point + step * m;
      const double d = solidDepth(mesh, p);
      ++evaluations;
      if (d > next.depth) next = {p, d};
    }
    if (next.depth > c.depth)
      c = next;
    else
      step *= 0.5;
  }
  return c;
}

}  // namespace

SolidMesh makeSolid(const collision::TriangleMesh& mesh) {
  SolidMesh out;
  if (mesh.vertices.empty() || mesh.triangles.empty()) {
    out.degenerate = true;
    return out;
  }
  Vector3d lower = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d upper = -lower;
  for (const Vector3d& v : mesh.vertices) {
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
  out.lower = lower;
  out.upper = upper;
  const double diagonal = (upper - lower).norm();
  if (!(diagonal > 0.0) || !std::isfinite(diagonal)) {
    out.degenerate = true;
    return out;
  }
  // Weld on a grid of the weld tolerance (vertices that straddle a cell
  // boundary stay apart: harmless, the winding number spans such seams).
  const double cell = kWeldFraction * diagonal;
  std::map<std::array<long long, 3>, int> index;
  std::vector<int> weld(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vector3d q = (mesh.vertices[i] - lower) / cell;
    const std::array<long long, 3> key{std::llround(q.x()), std::llround(q.y()),
                                       std::llround(q.z())};
    auto [it, added] = index.emplace(key, static_cast<int>(out.vertices.size()));
    if (added) out.vertices.push_back(mesh.vertices[i]);
    weld[i] = it->second;
  }
  std::set<std::array<int, 3>> faces;
  std::map<std::pair<int, int>, int> edgeUse;
  const double minDoubleArea = kAreaFraction * diagonal * diagonal;
  for (const Vector3i& t : mesh.triangles) {
    const Vector3i w(weld[t[0]], weld[t[1]], weld[t[2]]);
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    const Vector3d &a = out.vertices[w[0]], &b = out.vertices[w[1]], &c = out.vertices[w[2]];
    if ((b - a).cross(c - a).norm() <= minDoubleArea) continue;
    std::array<int, 3> key{w[0], w[1], w[2]};
    std::sort(key.begin(), key.end());
    if (!faces.insert(key).second) {
      ++out.repeatedFaces;
      continue;
    }
    out.triangles.push_back(w);
    for (int e = 0; e < 3; ++e) {
      const int i = w[e], j = w[(e + 1) % 3];
      ++edgeUse[{std::min(i, j), std::max(i, j)}];
    }
  }
  for (const auto& [edge, uses] : edgeUse) out.boundaryEdges += uses % 2;
  out.degenerate = out.triangles.empty();
  return out;
}

double windingNumber(const SolidMesh& mesh, const Vector3d& p) {
  double total = 0.0;
  for (const Vector3i& t : mesh.triangles) {
    const Vector3d a = mesh.vertices[t[0]] - p;
    const Vector3d b = mesh.vertices[t[1]] - p;
    const Vector3d c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    // Van Oosterom and Strackee's solid angle of a triangle.
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    total += 2.0 * std::atan2(num, den);
  }
  return total / (4.0 * kPi);
}

double surfaceDistance(const SolidMesh& mesh, const Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vector3i& t : mesh.triangles) {
    best = std::min(best, pointTriangleDistance(p, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                mesh.vertices[t[2]]));
  }
  return best;
}

double solidDepth(const SolidMesh& mesh, const Vector3d& p) {
  if (mesh.triangles.empty()) return -std::numeric_limits<double>::infinity();
  const double d = surfaceDistance(mesh, p);
  return std::abs(windingNumber(mesh, p)) >= kInside ? d : -d;
}

InscribedSphere largestInscribedSphere(const SolidMesh& mesh, bool planar, double budget) {
  InscribedSphere out;
  if (mesh.degenerate) {
    out.note = "the mesh is empty or degenerate (no triangle of non-zero area)";
    return out;
  }
  const double tris = static_cast<double>(mesh.triangles.size());
  // A candidate, like a refinement step, costs two passes over the
  // triangles (winding number and distance); a medial ray one pass.
  const double evaluations = std::max(64.0, budget / (2.0 * tris));
  const auto gridPoints = static_cast<std::size_t>(std::clamp(evaluations * 0.4, 27.0, 8000.0));
  const auto rays = static_cast<std::size_t>(std::clamp(evaluations * 0.1, 16.0, 1000.0));
  // The refinement's share: about half of the budget, over kRefined searches.
  const int refineEvaluations =
      static_cast<int>(std::clamp(evaluations * 0.5 / kRefined, 60.0, 800.0));

  std::vector<Vector3d> points;
  Vector3d side = mesh.upper - mesh.lower;
  if (planar) side.z() = 0.0;
  const int axes = planar ? 2 : 3;
  // Sides below a hundredth of the diagonal count as that much, so that a
  // flat box cannot ask for a grid finer than gridPoints.
  double volume = 1.0;
  for (int a = 0; a < axes; ++a) volume *= std::max(side[a], 0.01 * side.norm());
  const double h = std::pow(volume / static_cast<double>(gridPoints), 1.0 / axes);
  std::array<int, 3> n{1, 1, 1};
  for (int a = 0; a < axes; ++a) {
    n[a] = static_cast<int>(std::clamp(std::round(side[a] / h), 1.0, double(gridPoints)));
  }
  for (int i = 0; i < n[0]; ++i) {
    for (int j = 0; j < n[1]; ++j) {
      for (int k = 0; k < n[2]; ++k) {
        Vector3d p = mesh.lower + Vector3d((i + 0.5) * side.x() / n[0], (j + 0.5) * side.y() / n[1],
                                           (k + 0.5) * side.z() / n[2]);
        if (planar) p.z() = 0.0;
        points.push_back(p);
      }
    }
  }
  // Medial points: half way to the next surface along a face's normal,
  // both ways (the orientation may be either). They find thin parts that
  // the grid steps over. In the plane, the ray lies in z = 0.
  const std::size_t stride = std::max<std::size_t>(1, mesh.triangles.size() / rays);
  for (std::size_t f = 0; f < mesh.triangles.size(); f += stride) {
    const Vector3i& t = mesh.triangles[f];
    const Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    Vector3d centre = (a + b + c) / 3.0;
    Vector3d normal = (b - a).cross(c - a);
    if (planar) {
      centre.z() = 0.0;
      normal.z() = 0.0;
    }
    if (normal.norm() < 1e-12 * side.norm()) continue;
    normal.normalize();
    for (double sign : {1.0, -1.0}) {
      const Vector3d d = sign * normal;
      const Vector3d o = centre + 1e-9 * side.norm() * d;
      double hit = std::numeric_limits<double>::infinity();
      for (const Vector3i& u : mesh.triangles) {
        hit = std::min(
            hit, rayDistance(o, d, mesh.vertices[u[0]], mesh.vertices[u[1]], mesh.vertices[u[2]]));
      }
      if (std::isfinite(hit)) points.push_back(o + 0.5 * hit * d);
    }
  }

  std::vector<Candidate> inside;
  for (const Vector3d& p : points) {
    if (std::abs(windingNumber(mesh, p)) < kInside) continue;
    const double d = surfaceDistance(mesh, p);
    if (d > 0.0) inside.push_back({p, d});  // not a point on the surface itself
  }
  out.candidates = points.size();
  std::ostringstream note;
  note << points.size() << " candidate centres (" << n[0] * n[1] * n[2] << " on a grid, "
       << points.size() - static_cast<std::size_t>(n[0] * n[1] * n[2]) << " medial)";
  if (mesh.repeatedFaces > 0) note << ", " << mesh.repeatedFaces << " repeated faces dropped";
  if (mesh.boundaryEdges > 0) {
    note << ", the mesh is open (" << mesh.boundaryEdges
         << " boundary edges; inside means a winding number of at least 0.6)";
  }
  if (inside.empty()) {
    note << ": none is inside the mesh";
    out.note = note.str();
    return out;
  }
  std::sort(inside.begin(), inside.end(),
            [](const Candidate& x, const Candidate& y) { return x.depth > y.depth; });
  Candidate best = inside.front();
  for (std::size_t i = 0; i < std::min(kRefined, inside.size()); ++i) {
    const Candidate c =
        refine(mesh, inside[i], 0.5 * std::min(h, inside[i].depth), planar, refineEvaluations);
    if (c.depth > best.depth) best = c;
  }
  out.found = best.depth > 0.0;
  out.centre = best.point;
  out.radius = best.depth;
  out.note = note.str();
  return out;
}

}  // namespace qmp::problem::detail
