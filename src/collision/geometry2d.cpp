#include "qmp/collision/geometry2d.h"

#include <algorithm>
#include <cmath>

namespace qmp::collision {

namespace {

Eigen::Vector2d axisU(const OrientedRect& r) { return {std::cos(r.angle), std::sin(r.angle)}; }
Eigen::Vector2d axisV(const OrientedRect& r) { return {-std::sin(r.angle), std::cos(r.angle)}; }

/// Half the length of the rectangle's shadow on the line along `n`.
double shadowRadius(const OrientedRect& r, const Eigen::Vector2d& u, const Eigen::Vector2d& v,
                    const Eigen::Vector2d& n) {
  return r.halfExtents.x() * std::abs(u.dot(n)) + r.halfExtents.y() * std::abs(v.dot(n));
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Segment& s) {
  const Eigen::Vector2d ab = s.b - s.a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (s.a + t * ab - p).norm();
}

}  // namespace

Eigen::Vector2d Pose2::apply(const Eigen::Vector2d& p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
}

OrientedRect OrientedRect::fromBounds(double xmin, double ymin, double xmax, double ymax) {
  OrientedRect r;
  r.centre = {0.5 * (xmin + xmax), 0.5 * (ymin + ymax)};
  r.halfExtents = {0.5 * (xmax - xmin), 0.5 * (ymax - ymin)};
  return r;
}

OrientedRect OrientedRect::alongSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                        double width) {
  const Eigen::Vector2d d = b - a;
  OrientedRect r;
  r.centre = 0.5 * (a + b);
  r.halfExtents = {0.5 * d.norm(), 0.5 * width};
  r.angle = std::atan2(d.y(), d.x());
  return r;
}

OrientedRect transformed(const Pose2& pose, const OrientedRect& r) {
  OrientedRect out = r;
  out.centre = pose.apply(r.centre);
  out.angle = r.angle + pose.theta;
  return out;
}

Disk transformed(const Pose2& pose, const Disk& d) { return {pose.apply(d.centre), d.radius}; }

bool intersects(const OrientedRect& a, const OrientedRect& b) {
  const Eigen::Vector2d au = axisU(a), av = axisV(a), bu = axisU(b), bv = axisV(b);
  const Eigen::Vector2d t = b.centre - a.centre;
  for (const Eigen::Vector2d* n : {&au, &av, &bu, &bv}) {
    if (std::abs(t.dot(*n)) > shadowRadius(a, au, av, *n) + shadowRadius(b, bu, bv, *n))
      return false;
  }
  return true;
}

bool intersects(const OrientedRect& r, const Disk& d) {
  const Eigen::Vector2d t = d.centre - r.centre;
  const Eigen::Vector2d local(t.dot(axisU(r)), t.dot(axisV(r)));
  const Eigen::Vector2d nearest(std::clamp(local.x(), -r.halfExtents.x(), r.halfExtents.x()),
                                std::clamp(local.y(), -r.halfExtents.y(), r.halfExtents.y()));
  return (local - nearest).squaredNorm() <= d.radius * d.radius;
}

bool intersects(const Disk& a, const Disk& b) {
  const double r = a.radius + b.radius;
  return (a.centre - b.centre).squaredNorm() <= r * r;
}

bool intersects(const Segment& s, const OrientedRect& r) {
  const Eigen::Vector2d u = axisU(r), v = axisV(r);
  const Eigen::Vector2d mid = 0.5 * (s.a + s.b), half = 0.5 * (s.b - s.a);
  const Eigen::Vector2d t = mid - r.centre;
  const Eigen::Vector2d normal(-half.y(), half.x());
  for (const Eigen::Vector2d* n : {&u, &v, &normal}) {
    if (std::abs(t.dot(*n)) > shadowRadius(r, u, v, *n) + std::abs(half.dot(*n))) return false;
  }
  return true;
}

bool intersects(const Segment& s, const Disk& d) {
  return pointSegmentDistance(d.centre, s) <= d.radius;
}

double farthestPoint(const OrientedRect& r) {
  // The farthest point of a convex polygon from any point is a vertex.
  const Eigen::Vector2d u = axisU(r) * r.halfExtents.x(), v = axisV(r) * r.halfExtents.y();
  double best = 0.0;
  for (double su : {-1.0, 1.0})
    for (double sv : {-1.0, 1.0}) best = std::max(best, (r.centre + su * u + sv * v).norm());
  return best;
}

double farthestPoint(const Disk& d) { return d.centre.norm() + d.radius; }

PlanarScene::PlanarScene(std::vector<OrientedRect> bodyRects, std::vector<Disk> bodyDisks,
                         std::vector<OrientedRect> obstacles)
    : bodyRects_(std::move(bodyRects)),
      bodyDisks_(std::move(bodyDisks)),
      obstacles_(std::move(obstacles)) {
  for (const auto& r : bodyRects_) bodyRadius_ = std::max(bodyRadius_, farthestPoint(r));
  for (const auto& d : bodyDisks_) bodyRadius_ = std::max(bodyRadius_, farthestPoint(d));
}

bool PlanarScene::collides(const Pose2& pose) const {
  for (const auto& local : bodyRects_) {
    const OrientedRect r = transformed(pose, local);
    for (const auto& o : obstacles_)
      if (intersects(o, r)) return true;
  }
  for (const auto& local : bodyDisks_) {
    const Disk d = transformed(pose, local);
    for (const auto& o : obstacles_)
      if (intersects(o, d)) return true;
  }
  return false;
}

}  // namespace qmp::collision
