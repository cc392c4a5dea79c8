#include "qmp/robot/model.h"

#include <cassert>

namespace qmp::robot {

int Model::linkIndex(const std::string& linkName) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == linkName) return static_cast<int>(i);
  }
  return -1;
}

int Model::jointIndex(const std::string& jointName) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == jointName) return static_cast<int>(i);
  }
  return -1;
}

Data::Data(const Model& model)
    : linkPose(model.links.size(), Eigen::Isometry3d::Identity()),
      jointValue(model.joints.size(), 0.0) {}

namespace {

// The pose of link i from its parent's, which must be set already.
void placeLink(const Model& model, Data& data, const Eigen::Isometry3d& basePose, const double* q,
               std::size_t i) {
  const int j = model.links[i].parentJoint;
  if (j < 0) {
    data.linkPose[i] = basePose;
    return;
  }
  const Joint& joint = model.joints[static_cast<std::size_t>(j)];
  assert(joint.parentLink >= 0 && static_cast<std::size_t>(joint.parentLink) < i);
  double value = 0.0;
  if (joint.dof >= 0) {
    value = q[joint.dof];
  } else if (joint.mimicOf >= 0) {
    const Joint& master = model.joints[static_cast<std::size_t>(joint.mimicOf)];
    assert(master.dof >= 0);
    value = joint.multiplier * q[master.dof] + joint.offset;
  }
  data.jointValue[static_cast<std::size_t>(j)] = value;

  Eigen::Isometry3d& pose = data.linkPose[i];
  pose = data.linkPose[static_cast<std::size_t>(joint.parentLink)] * joint.origin;
  switch (joint.type) {
    case JointType::Revolute:
    case JointType::Continuous:
      pose.rotate(Eigen::AngleAxisd(value, joint.axis));
      break;
    case JointType::Prismatic:
      pose.translate(value * joint.axis);
      break;
    case JointType::Fixed:
      break;
  }
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Eigen::Isometry3d& basePose,
                       const double* q) {
  assert(data.linkPose.size() == model.links.size());
  assert(data.jointValue.size() == model.joints.size());
  // Links are stored parent first, so one forward sweep sees every parent
  // pose before it is needed.
  for (std::size_t i = 0; i < model.links.size(); ++i) placeLink(model, data, basePose, q, i);
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Isometry3d& basePose,
                       const double* q, const std::vector<int>& links) {
  assert(data.linkPose.size() == model.links.size());
  assert(data.jointValue.size() == model.joints.size());
  for (const int i : links) placeLink(model, data, basePose, q, static_cast<std::size_t>(i));
}

std::vector<int> withAncestors(const Model& model, const std::vector<int>& links) {
  std::vector<bool> needed(model.links.size(), false);
  for (int i : links) {
    while (i >= 0 && !needed[static_cast<std::size_t>(i)]) {
      needed[static_cast<std::size_t>(i)] = true;
      const int j = model.links[static_cast<std::size_t>(i)].parentJoint;
      i = j < 0 ? -1 : model.joints[static_cast<std::size_t>(j)].parentLink;
    }
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < needed.size(); ++i) {
    if (needed[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace qmp::robot
