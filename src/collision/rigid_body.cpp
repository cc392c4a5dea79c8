#include "qmp/collision/rigid_body.h"

#include <algorithm>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include "qmp/error.h"

namespace qmp::collision {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const Primitive& p) {
  if (p.shape == Primitive::Shape::Sphere) {
    if (!(p.size.x() > 0.0)) throw InputError("rigid body: a sphere needs a positive radius");
    return std::make_shared<fcl::Sphered>(p.size.x());
  }
  if (!(p.size.minCoeff() > 0.0)) throw InputError("rigid body: a box needs positive sides");
  return std::make_shared<fcl::Boxd>(p.size.x(), p.size.y(), p.size.z());
}

/// Radius of the smallest ball about the primitive's own centre holding it.
double localRadius(const Primitive& p) {
  return p.shape == Primitive::Shape::Sphere ? p.size.x() : 0.5 * p.size.norm();
}

}  // namespace

Primitive Primitive::box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  Primitive p;
  p.size = size;
  p.pose.translation() = centre;
  return p;
}

Primitive Primitive::boxBetween(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
  return box(upper - lower, 0.5 * (lower + upper));
}

Primitive Primitive::sphere(double radius, const Eigen::Vector3d& centre) {
  Primitive p;
  p.shape = Shape::Sphere;
  p.size = {radius, 0.0, 0.0};
  p.pose.translation() = centre;
  return p;
}

struct RigidBodyScene::Impl {
  struct Part {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    Eigen::Isometry3d pose;        // in the body frame (bodies) or the world (obstacles)
    double radius;                 // bounding ball about pose.translation()
    Eigen::Vector3d lower, upper;  // world AABB, obstacles only
  };
  std::vector<Part> body, obstacles;
  double bodyRadius{0.0};
};

RigidBodyScene::RigidBodyScene(const std::vector<Primitive>& body,
                               const std::vector<Primitive>& obstacles)
    : impl_(std::make_unique<Impl>()) {
  for (const auto& p : body) {
    impl_->body.push_back({makeGeometry(p), p.pose, localRadius(p), {}, {}});
    double far = 0.0;
    if (p.shape == Primitive::Shape::Sphere) {
      far = p.pose.translation().norm() + p.size.x();
    } else {
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d local(((corner & 1) ? 0.5 : -0.5) * p.size.x(),
                                    ((corner & 2) ? 0.5 : -0.5) * p.size.y(),
                                    ((corner & 4) ? 0.5 : -0.5) * p.size.z());
        far = std::max(far, (p.pose * local).norm());
      }
    }
    impl_->bodyRadius = std::max(impl_->bodyRadius, far);
  }
  for (const auto& p : obstacles) {
    Impl::Part part{makeGeometry(p), p.pose, localRadius(p), {}, {}};
    // World AABB of the obstacle: the local AABB's extent rotated into place.
    const Eigen::Vector3d half = p.shape == Primitive::Shape::Sphere
                                     ? Eigen::Vector3d(Eigen::Vector3d::Constant(p.size.x()))
                                     : Eigen::Vector3d(0.5 * p.size);
    const Eigen::Vector3d extent = p.pose.linear().cwiseAbs() * half;
    part.lower = p.pose.translation() - extent;
    part.upper = p.pose.translation() + extent;
    impl_->obstacles.push_back(std::move(part));
  }
}

RigidBodyScene::~RigidBodyScene() = default;
RigidBodyScene::RigidBodyScene(RigidBodyScene&&) noexcept = default;
RigidBodyScene& RigidBodyScene::operator=(RigidBodyScene&&) noexcept = default;

double RigidBodyScene::bodyRadius() const { return impl_->bodyRadius; }

bool RigidBodyScene::collides(const Eigen::Isometry3d& bodyPose) const {
  const fcl::CollisionRequestd request;  // first contact only, no contact details
  for (const auto& part : impl_->body) {
    const Eigen::Isometry3d pose = bodyPose * part.pose;
    const Eigen::Vector3d c = pose.translation();
    for (const auto& obstacle : impl_->obstacles) {
      // Cheap rejection: the part's bounding ball misses the obstacle's AABB.
      const Eigen::Vector3d nearest = c.cwiseMax(obstacle.lower).cwiseMin(obstacle.upper);
      if ((nearest - c).squaredNorm() > part.radius * part.radius) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(part.geometry.get(), pose, obstacle.geometry.get(), obstacle.pose, request,
                       result) > 0)
        return true;
    }
  }
  return false;
}

}  // namespace qmp::collision
