#include "ray_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qmp::collision::detail {
namespace {

constexpr int kLeafSize = 4;

// The ray's entry distance into the box, or infinity if it misses it. The
// box is widened by a relative 1e-9 of its size so that rounding never
// culls a box holding the nearest triangle.
double entry(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
             const Eigen::Vector3d& origin, const Eigen::Vector3d& inverse) {
  const Eigen::Vector3d pad =
      Eigen::Vector3d::Constant(1e-9 * (upper - lower).cwiseAbs().maxCoeff() + 1e-300);
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double lo = lower[k] - pad[k], hi = upper[k] + pad[k];
    if (!std::isfinite(inverse[k])) {  // parallel to this slab
      if (origin[k] < lo || origin[k] > hi) return INFINITY;
      continue;
    }
    double a = (lo - origin[k]) * inverse[k];
    double b = (hi - origin[k]) * inverse[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 && t1 >= 0.0 ? std::max(t0, 0.0) : INFINITY;
}

}  // namespace

double rayTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                   const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d p = dir.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return INFINITY;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return INFINITY;
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = dir.dot(qv) * inv;
  if (v < 0.0 || u + v > 1.0) return INFINITY;
  return e2.dot(qv) * inv;
}

RayTree::RayTree(const TriangleMesh& mesh) : mesh_(mesh) {
  const std::size_t n = mesh.triangles.size();
  order_.resize(n);
  centroid_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    order_[i] = static_cast<int>(i);
    const Eigen::Vector3i& t = mesh.triangles[i];
    centroid_[i] = (mesh.vertices[static_cast<std::size_t>(t[0])] +
                    mesh.vertices[static_cast<std::size_t>(t[1])] +
                    mesh.vertices[static_cast<std::size_t>(t[2])]) /
                   3.0;
  }
  nodes_.reserve(2 * n / kLeafSize + 2);
  if (n > 0) build(0, static_cast<int>(n));
}

int RayTree::build(int first, int count) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-INFINITY);
  Eigen::Vector3d clo = lower, chi = upper;
  for (int i = first; i < first + count; ++i) {
    const auto ti = static_cast<std::size_t>(order_[static_cast<std::size_t>(i)]);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = mesh_.vertices[static_cast<std::size_t>(mesh_.triangles[ti][k])];
      lower = lower.cwiseMin(v);
      upper = upper.cwiseMax(v);
    }
    clo = clo.cwiseMin(centroid_[ti]);
    chi = chi.cwiseMax(centroid_[ti]);
  }
  nodes_[static_cast<std::size_t>(id)].lower = lower;
  nodes_[static_cast<std::size_t>(id)].upper = upper;
  nodes_[static_cast<std::size_t>(id)].first = first;
  nodes_[static_cast<std::size_t>(id)].count = count;
  if (count <= kLeafSize) return id;
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const int half = count / 2;
  auto begin = order_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [&](int a, int b) {
    return centroid_[static_cast<std::size_t>(a)][axis] <
           centroid_[static_cast<std::size_t>(b)][axis];
  });
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

double RayTree::nearest(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                        double minDistance, std::size_t skip) const {
  double best = INFINITY;
  if (nodes_.empty()) return best;
  const Eigen::Vector3d inverse = dir.cwiseInverse();
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    const double at = entry(node.lower, node.upper, origin, inverse);
    if (!(at < INFINITY) || at > best) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const auto ti = static_cast<std::size_t>(order_[static_cast<std::size_t>(i)]);
        if (ti == skip) continue;
        const Eigen::Vector3i& t = mesh_.triangles[ti];
        const double d = rayTriangle(origin, dir, mesh_.vertices[static_cast<std::size_t>(t[0])],
                                     mesh_.vertices[static_cast<std::size_t>(t[1])],
                                     mesh_.vertices[static_cast<std::size_t>(t[2])]);
        if (d > minDistance && d < best) best = d;
      }
      continue;
    }
    stack.push_back(node.left);
    stack.push_back(node.right);
  }
  return best;
}

}  // namespace qmp::collision::detail
