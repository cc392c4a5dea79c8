#include "qmp/collision/robot_checker.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

#include <ompl/util/Console.h>

namespace qmp::collision {
namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    int& p = parent[static_cast<std::size_t>(i)];
    p = parent[static_cast<std::size_t>(p)];
    i = p;
  }
  return i;
}

std::pair<int, int> ordered(int a, int b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

}  // namespace

std::string describe(const Contact& contact) {
  return "link '" + contact.linkA + "' touches " +
         (contact.kind == Contact::Kind::Obstacle ? "obstacle '" : "link '") + contact.other + "'";
}

std::vector<int> rigidBodies(const robot::Model& model) {
  std::vector<int> parent(model.links.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const robot::Joint& j : model.joints) {
    if (j.type != robot::JointType::Fixed || j.parentLink < 0 || j.childLink < 0) continue;
    const int a = findRoot(parent, j.parentLink);
    const int b = findRoot(parent, j.childLink);
    parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  std::vector<int> body(model.links.size());
  for (std::size_t i = 0; i < body.size(); ++i) body[i] = findRoot(parent, static_cast<int>(i));
  return body;
}

RobotCollisionChecker::RobotCollisionChecker(std::shared_ptr<const robot::Model> model,
                                             std::shared_ptr<const World> world,
                                             std::vector<bool> activeLinks,
                                             const LinkPairs& disabledPairs, bool selfCollision)
    : RobotCollisionChecker(model, std::make_shared<const RobotGeometry>(*model), std::move(world),
                            std::move(activeLinks), disabledPairs, selfCollision) {}

RobotCollisionChecker::RobotCollisionChecker(std::shared_ptr<const robot::Model> model,
                                             std::shared_ptr<const RobotGeometry> geometry,
                                             std::shared_ptr<const World> world,
                                             std::vector<bool> activeLinks,
                                             const LinkPairs& disabledPairs, bool selfCollision)
    : model_(std::move(model)),
      geometry_(std::move(geometry)),
      world_(world ? std::move(world) : std::make_shared<const World>()),
      active_(std::move(activeLinks)),
      scratch_([model = model_, shapes = geometry_] {
        return Scratch(*model, shapes->shapes().size());
      }) {
  const std::size_t nLinks = model_->links.size();
  if (active_.empty()) active_.assign(nLinks, true);
  if (active_.size() != nLinks || geometry_->linkCount() != nLinks) {
    throw std::invalid_argument(
        "RobotCollisionChecker: active-link mask or geometry does not "
        "match the model's link count");
  }
  const std::vector<LinkShape>& shapes = geometry_->shapes();
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (active_[static_cast<std::size_t>(shapes[i].link)])
      activeShapes_.push_back(static_cast<int>(i));
  }
  std::vector<int> shapeLinks;
  for (const int i : activeShapes_) shapeLinks.push_back(shapes[static_cast<std::size_t>(i)].link);
  posedLinks_ = robot::withAncestors(*model_, shapeLinks);

  if (!selfCollision) return;
  std::set<std::pair<int, int>> excluded;
  for (const auto& [nameA, nameB] : disabledPairs) {
    const int a = model_->linkIndex(nameA);
    const int b = model_->linkIndex(nameB);
    if (a < 0 || b < 0) {
      OMPL_WARN("disabled collision pair (%s, %s) of robot '%s': link '%s' does not exist, skipped",
                nameA.c_str(), nameB.c_str(), model_->name.c_str(),
                (a < 0 ? nameA : nameB).c_str());
      continue;
    }
    excluded.insert(ordered(a, b));
  }
  const std::vector<int> body = rigidBodies(*model_);
  std::set<std::pair<int, int>> adjacentBodies;
  for (const robot::Joint& j : model_->joints) {
    if (j.type == robot::JointType::Fixed || j.parentLink < 0 || j.childLink < 0) continue;
    adjacentBodies.insert(ordered(body[static_cast<std::size_t>(j.parentLink)],
                                  body[static_cast<std::size_t>(j.childLink)]));
  }
  for (int a = 0; a < static_cast<int>(nLinks); ++a) {
    if (!active_[static_cast<std::size_t>(a)] || !geometry_->hasShapes(a)) continue;
    for (int b = a + 1; b < static_cast<int>(nLinks); ++b) {
      if (!active_[static_cast<std::size_t>(b)] || !geometry_->hasShapes(b)) continue;
      const int ba = body[static_cast<std::size_t>(a)];
      const int bb = body[static_cast<std::size_t>(b)];
      if (ba == bb || adjacentBodies.count(ordered(ba, bb)) || excluded.count({a, b})) continue;
      selfLinkPairs_.emplace_back(a, b);
      for (int i = geometry_->linkBegin(a); i < geometry_->linkEnd(a); ++i) {
        for (int k = geometry_->linkBegin(b); k < geometry_->linkEnd(b); ++k) {
          selfShapePairs_.emplace_back(i, k);
        }
      }
    }
  }
}

RobotCollisionChecker::Scratch::Scratch(const robot::Model& model, std::size_t shapeCount)
    : data(model), shapePose(shapeCount, Eigen::Isometry3d::Identity()), shapeBox(shapeCount) {}

RobotCollisionChecker::Scratch RobotCollisionChecker::makeScratch() const {
  return Scratch(*model_, geometry_->shapes().size());
}

void RobotCollisionChecker::placeShapes(const Eigen::Isometry3d& base, const double* q,
                                        Scratch& scratch) const {
  robot::forwardKinematics(*model_, scratch.data, base, q, posedLinks_);
  const std::vector<LinkShape>& shapes = geometry_->shapes();
  for (const int i : activeShapes_) {
    const auto si = static_cast<std::size_t>(i);
    const LinkShape& s = shapes[si];
    scratch.shapePose[si] = scratch.data.linkPose[static_cast<std::size_t>(s.link)] * s.origin;
    scratch.shapeBox[si] = worldAabb(s.shape, scratch.shapePose[si]);
  }
}

bool RobotCollisionChecker::shapesTouch(std::size_t a, std::size_t b,
                                        const Scratch& scratch) const {
  const std::vector<LinkShape>& shapes = geometry_->shapes();
  return scratch.shapeBox[a].overlaps(scratch.shapeBox[b]) &&
         intersects(shapes[a].shape, scratch.shapePose[a], shapes[b].shape, scratch.shapePose[b]);
}

bool RobotCollisionChecker::isFree(const Eigen::Isometry3d& base, const double* q) const {
  return isFree(base, q, scratch_.local());
}

bool RobotCollisionChecker::isFree(const Eigen::Isometry3d& base, const double* q,
                                   Scratch& scratch) const {
  placeShapes(base, q, scratch);
  const std::vector<LinkShape>& shapes = geometry_->shapes();
  if (!world_->empty()) {
    for (const int i : activeShapes_) {
      const auto si = static_cast<std::size_t>(i);
      if (world_->firstContact(shapes[si].shape, scratch.shapePose[si], scratch.shapeBox[si]) >= 0)
        return false;
    }
  }
  for (const auto& [a, b] : selfShapePairs_) {
    if (shapesTouch(static_cast<std::size_t>(a), static_cast<std::size_t>(b), scratch))
      return false;
  }
  return true;
}

std::vector<Contact> RobotCollisionChecker::contacts(const Eigen::Isometry3d& base,
                                                     const double* q) const {
  return contacts(base, q, scratch_.local());
}

std::vector<Contact> RobotCollisionChecker::contacts(const Eigen::Isometry3d& base, const double* q,
                                                     Scratch& scratch) const {
  placeShapes(base, q, scratch);
  const std::vector<LinkShape>& shapes = geometry_->shapes();
  std::set<std::pair<int, int>> seenObstacle, seenLink;
  std::vector<Contact> out;
  for (const int i : activeShapes_) {
    const auto si = static_cast<std::size_t>(i);
    scratch.hits.clear();
    world_->allContacts(shapes[si].shape, scratch.shapePose[si], scratch.shapeBox[si],
                        scratch.hits);
    for (const int o : scratch.hits) {
      if (!seenObstacle.insert({shapes[si].link, o}).second) continue;
      out.push_back({model_->links[static_cast<std::size_t>(shapes[si].link)].name,
                     world_->obstacles()[static_cast<std::size_t>(o)].name,
                     Contact::Kind::Obstacle});
    }
  }
  for (const auto& [a, b] : selfShapePairs_) {
    const auto sa = static_cast<std::size_t>(a);
    const auto sb = static_cast<std::size_t>(b);
    const std::pair<int, int> links{shapes[sa].link, shapes[sb].link};
    if (seenLink.count(links) || !shapesTouch(sa, sb, scratch)) continue;
    seenLink.insert(links);
    out.push_back({model_->links[static_cast<std::size_t>(links.first)].name,
                   model_->links[static_cast<std::size_t>(links.second)].name,
                   Contact::Kind::Link});
  }
  return out;
}

}  // namespace qmp::collision
