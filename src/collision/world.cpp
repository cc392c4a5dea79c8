#include "qmp/collision/world.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "qmp/error.h"

namespace qmp::collision {

int World::find(const std::string& name) const {
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    if (obstacles_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int World::firstContact(const Shape& shape, const Eigen::Isometry3d& pose, const Aabb& box) const {
  if (!box.overlaps(bounds_)) return -1;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    if (o.box.overlaps(box) && intersects(shape, pose, o.shape, o.pose)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void World::allContacts(const Shape& shape, const Eigen::Isometry3d& pose, const Aabb& box,
                        std::vector<int>& out) const {
  if (!box.overlaps(bounds_)) return;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    if (o.box.overlaps(box) && intersects(shape, pose, o.shape, o.pose)) {
      out.push_back(static_cast<int>(i));
    }
  }
}

double World::thinnestPart() const {
  double thinnest = INFINITY;
  for (const Obstacle& o : obstacles_) {
    if (o.shape.thinnest > 0.0) thinnest = std::min(thinnest, o.shape.thinnest);
  }
  return thinnest;
}

World::Builder::Builder(std::shared_ptr<MeshCache> meshes) : factory_(std::move(meshes)) {}

World::Builder& World::Builder::add(const std::string& name, const robot::Geometry& geometry,
                                    const Eigen::Isometry3d& pose) {
  if (name.empty()) throw InputError("obstacle: the name is empty");
  if (world_.find(name) >= 0) {
    throw InputError("obstacle '" + name + "': the name is used twice");
  }
  Obstacle o;
  o.name = name;
  o.shape = factory_.make(geometry, "obstacle '" + name + "'");
  o.pose = pose * geometry.origin;
  o.box = worldAabb(o.shape, o.pose);
  world_.bounds_.extend(o.box);
  world_.obstacles_.push_back(std::move(o));
  return *this;
}

World::Builder& World::Builder::addBox(const std::string& name, const Eigen::Vector3d& sides,
                                       const Eigen::Isometry3d& pose) {
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Box;
  g.size = sides;
  return add(name, g, pose);
}

World::Builder& World::Builder::addSphere(const std::string& name, double radius,
                                          const Eigen::Isometry3d& pose) {
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Sphere;
  g.size = Eigen::Vector3d(radius, 0.0, 0.0);
  return add(name, g, pose);
}

World::Builder& World::Builder::addCylinder(const std::string& name, double radius, double length,
                                            const Eigen::Isometry3d& pose) {
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Cylinder;
  g.size = Eigen::Vector3d(radius, length, 0.0);
  return add(name, g, pose);
}

World::Builder& World::Builder::addMesh(const std::string& name, const std::string& path,
                                        const Eigen::Vector3d& scale,
                                        const Eigen::Isometry3d& pose) {
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Mesh;
  g.meshPath = path;
  g.scale = scale;
  return add(name, g, pose);
}

std::shared_ptr<const World> World::Builder::build() {
  auto world = std::make_shared<const World>(std::move(world_));
  world_ = World();
  return world;
}

}  // namespace qmp::collision
