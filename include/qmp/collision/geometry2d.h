/// @file
/// @brief Planar shapes and exact intersection tests, for the built-in 2-D
/// problems (rigid bodies in SE2 and planar arms).
///
/// Shapes are closed sets: touching counts as intersecting, so a valid state
/// keeps a strictly positive clearance. Rectangle tests use the separating
/// axis theorem, which is exact for convex polygons.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace qmp::collision {

/// A rigid placement in the plane: rotate by theta, then translate.
struct Pose2 {
  double x{0.0}, y{0.0}, theta{0.0};
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
};

/// A rectangle of half side lengths `halfExtents`, rotated by `angle` about its centre.
struct OrientedRect {
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
  Eigen::Vector2d halfExtents{Eigen::Vector2d::Zero()};
  double angle{0.0};

  /// The axis-aligned rectangle [xmin, xmax] x [ymin, ymax].
  static OrientedRect fromBounds(double xmin, double ymin, double xmax, double ymax);
  /// The rectangle of thickness `width` around the segment a-b (a link of an arm).
  static OrientedRect alongSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   double width);
};

struct Disk {
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
  double radius{0.0};
};

struct Segment {
  Eigen::Vector2d a{Eigen::Vector2d::Zero()}, b{Eigen::Vector2d::Zero()};
};

OrientedRect transformed(const Pose2& pose, const OrientedRect& r);
Disk transformed(const Pose2& pose, const Disk& d);

bool intersects(const OrientedRect& a, const OrientedRect& b);
bool intersects(const OrientedRect& r, const Disk& d);
bool intersects(const Disk& a, const Disk& b);
bool intersects(const Segment& s, const OrientedRect& r);
bool intersects(const Segment& s, const Disk& d);

/// Distance of the farthest point of the shape from the origin of its frame.
double farthestPoint(const OrientedRect& r);
double farthestPoint(const Disk& d);

/// A rigid planar body (rectangles and disks in its own frame) among
/// rectangular obstacles. Immutable after construction, so one instance may
/// be queried from any number of threads.
class PlanarScene {
 public:
  PlanarScene(std::vector<OrientedRect> bodyRects, std::vector<Disk> bodyDisks,
              std::vector<OrientedRect> obstacles);

  /// True if the body placed at `pose` touches an obstacle.
  bool collides(const Pose2& pose) const;
  /// Farthest body point from the body origin (for displacement bounds).
  double bodyRadius() const { return bodyRadius_; }
  const std::vector<OrientedRect>& obstacles() const { return obstacles_; }

 private:
  std::vector<OrientedRect> bodyRects_;
  std::vector<Disk> bodyDisks_;
  std::vector<OrientedRect> obstacles_;
  double bodyRadius_{0.0};
};

}  // namespace qmp::collision
