#include "qmp/collision/robot_displacement.h"

#include <algorithm>
#include <cmath>

namespace qmp::collision {
namespace {

using robot::Joint;
using robot::JointType;
using robot::Model;

// No active collision point below: a value smaller than any distance.
constexpr double kNone = -1.0;

// Largest |joint value| a prismatic joint can take (0 for other joints):
// how far its child's origin can slide from the joint origin.
double travel(const Model& model, const Joint& j) {
  if (j.type != JointType::Prismatic) return 0.0;
  double t = std::max(std::abs(j.lower), std::abs(j.upper));
  if (j.mimicOf >= 0) {
    const Joint& master = model.joints[static_cast<std::size_t>(j.mimicOf)];
    t = std::max({t, std::abs(j.multiplier * master.lower + j.offset),
                  std::abs(j.multiplier * master.upper + j.offset)});
  }
  return t;
}

double distanceToLine(const Eigen::Vector3d& x, const Eigen::Vector3d& direction) {
  return (x - x.dot(direction) * direction).norm();
}

class ReachBuilder {
 public:
  ReachBuilder(const Model& model, const RobotGeometry& geometry, const std::vector<bool>& active)
      : model_(model), geometry_(geometry), active_(active) {
    const std::size_t n = model.links.size();
    children_.resize(n);
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      const int parent = model.joints[j].parentLink;
      if (parent >= 0) children_[static_cast<std::size_t>(parent)].push_back(static_cast<int>(j));
    }
    // Parents come before children, so a reverse sweep sees every child's
    // subtree radius before its parent needs it.
    subtree_.assign(n, kNone);
    for (std::size_t k = n; k-- > 0;) {
      double r = ownRadius(static_cast<int>(k));
      for (const int ji : children_[k]) {
        const Joint& j = model.joints[static_cast<std::size_t>(ji)];
        const double child = subtree_[static_cast<std::size_t>(j.childLink)];
        if (child == kNone) continue;
        r = std::max(r, j.origin.translation().norm() + travel(model, j) + child);
      }
      subtree_[k] = r;
    }
  }

  double subtree(int link) const { return subtree_[static_cast<std::size_t>(link)]; }

  // Largest distance from the line through the joint frame's origin along
  // `axis` of any active point of `link` (placed at `linkInJoint`) and of
  // everything below it, over all configurations.
  double aboutAxis(int link, const Eigen::Isometry3d& linkInJoint,
                   const Eigen::Vector3d& axis) const {
    double r = kNone;
    for (int i = geometry_.linkBegin(link); i < geometry_.linkEnd(link); ++i) {
      if (!isActive(link)) break;
      const LinkShape& s = geometry_.shapes()[static_cast<std::size_t>(i)];
      r = std::max(
          r, maxDistanceToLine(s.shape, linkInJoint * s.origin, Eigen::Vector3d::Zero(), axis));
    }
    for (const int ji : children_[static_cast<std::size_t>(link)]) {
      const Joint& j = model_.joints[static_cast<std::size_t>(ji)];
      const Eigen::Isometry3d jointPlace = linkInJoint * j.origin;
      if (j.type == JointType::Fixed) {
        r = std::max(r, aboutAxis(j.childLink, jointPlace, axis));
        continue;
      }
      const double child = subtree(j.childLink);
      if (child == kNone) continue;
      r = std::max(r, distanceToLine(jointPlace.translation(), axis) + travel(model_, j) + child);
    }
    return r;
  }

 private:
  bool isActive(int link) const {
    return active_.empty() || active_[static_cast<std::size_t>(link)];
  }
  double ownRadius(int link) const {
    double r = kNone;
    if (!isActive(link)) return r;
    for (int i = geometry_.linkBegin(link); i < geometry_.linkEnd(link); ++i) {
      const LinkShape& s = geometry_.shapes()[static_cast<std::size_t>(i)];
      r = std::max(r, boundingRadius(s.shape, s.origin));
    }
    return r;
  }

  const Model& model_;
  const RobotGeometry& geometry_;
  const std::vector<bool>& active_;
  std::vector<std::vector<int>> children_;
  std::vector<double> subtree_;
};

}  // namespace

RobotReach computeReach(const Model& model, const RobotGeometry& geometry,
                        const std::vector<bool>& activeLinks) {
  const ReachBuilder builder(model, geometry, activeLinks);
  RobotReach reach;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    if (model.links[i].parentJoint < 0) {
      reach.baseRadius = std::max(reach.baseRadius, builder.subtree(static_cast<int>(i)));
    }
  }
  // Speed of a point per unit of its own joint, and the dof that drives it.
  std::vector<double> jointReach(model.joints.size(), 0.0);
  std::vector<int> jointDof(model.joints.size(), -1);
  std::vector<double> gain(model.joints.size(), 1.0);
  for (std::size_t ji = 0; ji < model.joints.size(); ++ji) {
    const Joint& j = model.joints[ji];
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Continuous:
        jointReach[ji] =
            std::max(0.0, builder.aboutAxis(j.childLink, Eigen::Isometry3d::Identity(), j.axis));
        break;
      case JointType::Prismatic:
        jointReach[ji] = builder.subtree(j.childLink) == kNone ? 0.0 : 1.0;
        break;
      case JointType::Fixed:
        break;
    }
    if (j.dof >= 0) {
      jointDof[ji] = j.dof;
    } else if (j.mimicOf >= 0) {
      jointDof[ji] = model.joints[static_cast<std::size_t>(j.mimicOf)].dof;
      gain[ji] = std::abs(j.multiplier);
    }
  }
  // A dof that drives several joints (through mimics) moves a point by the
  // sum over those of its joints that lie above the point: for each joint,
  // add the same-dof joints above it, and take the largest such chain.
  reach.dofReach.assign(model.dofCount(), 0.0);
  for (std::size_t ji = 0; ji < model.joints.size(); ++ji) {
    const int dof = jointDof[ji];
    if (dof < 0) continue;
    double chain = gain[ji] * jointReach[ji];
    for (int link = model.joints[ji].parentLink; link >= 0;) {
      const int above = model.links[static_cast<std::size_t>(link)].parentJoint;
      if (above < 0) break;
      const auto ai = static_cast<std::size_t>(above);
      if (jointDof[ai] == dof) chain += gain[ai] * jointReach[ai];
      link = model.joints[ai].parentLink;
    }
    auto& r = reach.dofReach[static_cast<std::size_t>(dof)];
    r = std::max(r, chain);
  }
  return reach;
}

double maxDisplacement(const RobotReach& reach, double baseTranslation, double baseRotation,
                       const double* q1, const double* q2) {
  double d = baseTranslation + reach.baseRadius * baseRotation;
  for (std::size_t i = 0; i < reach.dofReach.size(); ++i) {
    d += reach.dofReach[i] * std::abs(q2[i] - q1[i]);
  }
  return d;
}

namespace {

// The shortest-arc angle between two rotations, robust near 0 and pi
// (unlike acos(w)).
double rotationAngle(const Eigen::Isometry3d& base1, const Eigen::Isometry3d& base2) {
  const Eigen::Quaterniond dr(base1.linear().transpose() * base2.linear());
  return 2.0 * std::atan2(dr.vec().norm(), std::abs(dr.w()));
}

}  // namespace

double baseDisplacement(const RobotReach& reach, const Eigen::Isometry3d& base1,
                        const Eigen::Isometry3d& base2) {
  return (base2.translation() - base1.translation()).norm() +
         reach.baseRadius * rotationAngle(base1, base2);
}

double maxDisplacement(const RobotReach& reach, const Eigen::Isometry3d& base1, const double* q1,
                       const Eigen::Isometry3d& base2, const double* q2) {
  return maxDisplacement(reach, (base2.translation() - base1.translation()).norm(),
                         rotationAngle(base1, base2), q1, q2);
}

}  // namespace qmp::collision
