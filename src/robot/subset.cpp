#include "qmp/robot/subset.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "qmp/error.h"

namespace qmp::robot {
namespace {

std::string prefix(const Model& model) {
  return model.sourcePath.empty() ? std::string("robot model") : model.sourcePath;
}

int requireLink(const Model& model, const std::string& name) {
  const int i = model.linkIndex(name);
  if (i < 0) throw InputError(prefix(model) + ": no link named '" + name + "'");
  return i;
}

/// The dof that drives joint j (its own, or its master's), -1 for fixed.
int drivingDof(const Model& model, const Joint& joint) {
  if (joint.dof >= 0) return joint.dof;
  if (joint.mimicOf >= 0) return model.joints[static_cast<std::size_t>(joint.mimicOf)].dof;
  return -1;
}

/// |d value / d q_dof| of the joint.
double gain(const Joint& joint) { return joint.mimicOf >= 0 ? std::abs(joint.multiplier) : 1.0; }

/// Largest |value| a prismatic joint reaches within its (master's) limits.
double maxTravel(const Model& model, const Joint& joint) {
  double lo = joint.lower, hi = joint.upper;
  if (joint.mimicOf >= 0) {
    const Joint& m = model.joints[static_cast<std::size_t>(joint.mimicOf)];
    lo = joint.multiplier * m.lower + joint.offset;
    hi = joint.multiplier * m.upper + joint.offset;
  }
  return std::max(std::abs(lo), std::abs(hi));
}

void checkRadius(const Model& model, const std::vector<double>& linkRadius) {
  if (linkRadius.size() != model.links.size()) {
    throw std::invalid_argument("linkRadius has " + std::to_string(linkRadius.size()) +
                                " entries for " + std::to_string(model.links.size()) + " links");
  }
}

}  // namespace

std::vector<int> jointsOfChain(const Model& model, const std::string& baseLink,
                               const std::string& tipLink) {
  const int base = requireLink(model, baseLink);
  const int tip = requireLink(model, tipLink);
  std::vector<int> joints;
  int link = tip;
  while (link != base) {
    const int j = model.links[static_cast<std::size_t>(link)].parentJoint;
    if (j < 0) {
      throw InputError(prefix(model) + ": link '" + baseLink +
                       "' is not on the path from the root to '" + tipLink + "'");
    }
    joints.push_back(j);
    link = model.joints[static_cast<std::size_t>(j)].parentLink;
  }
  std::reverse(joints.begin(), joints.end());
  return joints;
}

std::vector<int> jointsOfChain(const Model& model, const std::string& tipLink) {
  if (model.links.empty()) throw InputError(prefix(model) + ": the model has no links");
  return jointsOfChain(model, model.links.front().name, tipLink);
}

std::vector<int> dofsOf(const Model& model, const std::vector<int>& joints) {
  std::vector<int> dofs;
  for (const int j : joints) {
    const int dof = model.joints.at(static_cast<std::size_t>(j)).dof;
    if (dof >= 0) dofs.push_back(dof);
  }
  return dofs;
}

std::vector<int> dofsOfJoints(const Model& model, const std::vector<std::string>& jointNames) {
  std::vector<int> dofs;
  for (const std::string& name : jointNames) {
    const int j = model.jointIndex(name);
    if (j < 0) throw InputError(prefix(model) + ": no joint named '" + name + "'");
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (joint.mimicOf >= 0) {
      throw InputError(prefix(model) + ": joint '" + name + "' mimics '" +
                       model.joints[static_cast<std::size_t>(joint.mimicOf)].name +
                       "' and is not a degree of freedom");
    }
    if (joint.dof < 0) {
      throw InputError(prefix(model) + ": joint '" + name + "' is fixed, not a degree of freedom");
    }
    if (std::find(dofs.begin(), dofs.end(), joint.dof) != dofs.end()) {
      throw InputError(prefix(model) + ": joint '" + name + "' is listed twice");
    }
    dofs.push_back(joint.dof);
  }
  return dofs;
}

std::vector<int> firstDofs(const Model& model, int n) {
  if (n < 0 || static_cast<std::size_t>(n) > model.dofCount()) {
    throw InputError(prefix(model) + ": asked for the first " + std::to_string(n) +
                     " dofs of a robot with " + std::to_string(model.dofCount()));
  }
  std::vector<int> dofs(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) dofs[static_cast<std::size_t>(i)] = i;
  return dofs;
}

std::vector<bool> linksDependingOnlyOn(const Model& model, const std::vector<int>& dofs) {
  std::vector<bool> inSet(model.dofCount(), false);
  for (const int d : dofs) inSet.at(static_cast<std::size_t>(d)) = true;
  std::vector<bool> keep(model.links.size(), false);
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const int j = model.links[i].parentJoint;
    if (j < 0) {
      keep[i] = true;
      continue;
    }
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const int dof = drivingDof(model, joint);
    const bool jointOk = joint.type == JointType::Fixed || (dof >= 0 && inSet[dof]);
    keep[i] = jointOk && keep[static_cast<std::size_t>(joint.parentLink)];
  }
  return keep;
}

std::vector<double> jointReach(const Model& model, const std::vector<double>& linkRadius) {
  checkRadius(model, linkRadius);
  std::vector<double> reach(model.dofCount(), 0.0);
  std::vector<double> sum(model.dofCount(), 0.0);
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    if (linkRadius[l] < 0.0) continue;
    std::fill(sum.begin(), sum.end(), 0.0);
    // dist bounds |o - p| for the current joint frame origin o and any point
    // p of link l, in every configuration.
    double dist = linkRadius[l];
    int j = model.links[l].parentJoint;
    while (j >= 0) {
      const Joint& joint = model.joints[static_cast<std::size_t>(j)];
      const int dof = drivingDof(model, joint);
      if (joint.type == JointType::Prismatic) {
        if (dof >= 0) sum[dof] += gain(joint);
        dist += maxTravel(model, joint);
      } else if (joint.type != JointType::Fixed && dof >= 0) {
        sum[dof] += gain(joint) * dist;
      }
      dist += joint.origin.translation().norm();
      j = model.links[static_cast<std::size_t>(joint.parentLink)].parentJoint;
    }
    for (std::size_t d = 0; d < sum.size(); ++d) reach[d] = std::max(reach[d], sum[d]);
  }
  return reach;
}

double rootReach(const Model& model, const std::vector<double>& linkRadius) {
  checkRadius(model, linkRadius);
  double best = 0.0;
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    if (linkRadius[l] < 0.0) continue;
    double dist = linkRadius[l];
    for (int j = model.links[l].parentJoint; j >= 0;) {
      const Joint& joint = model.joints[static_cast<std::size_t>(j)];
      if (joint.type == JointType::Prismatic) dist += maxTravel(model, joint);
      dist += joint.origin.translation().norm();
      j = model.links[static_cast<std::size_t>(joint.parentLink)].parentJoint;
    }
    best = std::max(best, dist);
  }
  return best;
}

}  // namespace qmp::robot
