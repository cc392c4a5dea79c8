#include "level_robot.h"

#include <algorithm>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "qmp/collision/geometry.h"
#include "qmp/spaces/quotient_space.h"

namespace qmp::problem::detail {
namespace ob = ompl::base;

namespace {

const ob::State* basePart(const LevelLayout& layout, const ob::State* s) {
  return layout.compound() ? s->as<ob::CompoundState>()->components[0] : s;
}

const double* jointPart(const LevelLayout& layout, const ob::State* s) {
  const ob::State* r = layout.compound() ? s->as<ob::CompoundState>()->components[1] : s;
  return r->as<ob::RealVectorStateSpace::StateType>()->values;
}

/// The first n coordinates of the base box.
ob::RealVectorBounds baseBounds(unsigned n, const Eigen::Vector3d& lower,
                                const Eigen::Vector3d& upper) {
  ob::RealVectorBounds b(n);
  for (unsigned i = 0; i < n; ++i) {
    b.setLow(i, lower[i]);
    b.setHigh(i, upper[i]);
  }
  return b;
}

}  // namespace

void toConfiguration(const LevelLayout& layout, const ob::State* s, Eigen::Isometry3d& base,
                     double* q) {
  base.setIdentity();
  const ob::State* b = basePart(layout, s);
  switch (layout.base) {
    case LevelLayout::Base::Fixed:
      break;
    case LevelLayout::Base::R2: {
      const double* v = b->as<ob::RealVectorStateSpace::StateType>()->values;
      base.translation() = Eigen::Vector3d(v[0], v[1], 0.0);
      break;
    }
    case LevelLayout::Base::R3: {
      const double* v = b->as<ob::RealVectorStateSpace::StateType>()->values;
      base.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      break;
    }
    case LevelLayout::Base::SE2: {
      const auto* se2 = b->as<ob::SE2StateSpace::StateType>();
      base.translation() = Eigen::Vector3d(se2->getX(), se2->getY(), 0.0);
      base.linear() = Eigen::AngleAxisd(se2->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      break;
    }
    case LevelLayout::Base::SE3: {
      const auto* se3 = b->as<ob::SE3StateSpace::StateType>();
      const auto& r = se3->rotation();
      base.translation() = Eigen::Vector3d(se3->getX(), se3->getY(), se3->getZ());
      base.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
      break;
    }
  }
  std::copy(layout.rest.begin(), layout.rest.end(), q);
  if (!layout.hasJoints()) return;
  const double* v = layout.base == LevelLayout::Base::Fixed
                        ? s->as<ob::RealVectorStateSpace::StateType>()->values
                        : jointPart(layout, s);
  for (std::size_t i = 0; i < layout.dofs.size(); ++i) q[layout.dofs[i]] = v[i];
}

ob::StateSpacePtr makeLevelSpace(const LevelLayout& layout, const robot::Model& model,
                                 const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
  std::shared_ptr<ob::RealVectorStateSpace> joints;
  if (layout.hasJoints()) {
    joints = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(layout.dofs.size()));
    ob::RealVectorBounds jb(static_cast<unsigned>(layout.dofs.size()));
    for (std::size_t i = 0; i < layout.dofs.size(); ++i) {
      const auto& joint = model.joints[model.dofJoints[layout.dofs[i]]];
      jb.setLow(i, joint.lower);
      jb.setHigh(i, joint.upper);
      joints->setDimensionName(static_cast<unsigned>(i), joint.name);
    }
    joints->setBounds(jb);
  }
  ob::StateSpacePtr base;
  switch (layout.base) {
    case LevelLayout::Base::Fixed:
      return joints;
    case LevelLayout::Base::R2:
    case LevelLayout::Base::R3: {
      const unsigned n = layout.base == LevelLayout::Base::R2 ? 2 : 3;
      if (layout.bodyPoint.isZero(0.0)) {
        auto r = std::make_shared<ob::RealVectorStateSpace>(n);
        r->setBounds(baseBounds(n, lower, upper));
        return r;
      }
      // The body point ranges over the base box grown by its distance.
      const Eigen::Vector3d& p = layout.bodyPoint;
      const double reach = n == 2 ? p.head<2>().norm() : p.norm();
      auto r =
          std::make_shared<spaces::BodyPointSpace>(n, std::array<double, 3>{p.x(), p.y(), p.z()});
      r->setBounds(baseBounds(n, lower - Eigen::Vector3d::Constant(reach),
                              upper + Eigen::Vector3d::Constant(reach)));
      return r;
    }
    case LevelLayout::Base::SE2: {
      auto se2 = std::make_shared<ob::SE2StateSpace>();
      se2->setBounds(baseBounds(2, lower, upper));
      base = se2;
      break;
    }
    case LevelLayout::Base::SE3: {
      auto se3 = std::make_shared<ob::SE3StateSpace>();
      se3->setBounds(baseBounds(3, lower, upper));
      base = se3;
      break;
    }
  }
  if (!joints) return base;
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  compound->addSubspace(base, 1.0);
  compound->addSubspace(joints, 1.0);
  compound->lock();
  return compound;
}

LevelValidityChecker::LevelValidityChecker(const ob::SpaceInformationPtr& si,
                                           const LevelRobot& robot)
    : ob::StateValidityChecker(si),
      layout_(robot.layout),
      sphereRadius_(robot.sphereRadius),
      world_(robot.world),
      q_(std::max<std::size_t>(1, robot.layout.modelDofs), 0.0) {
  if (robot.isSphere()) {
    sphere_ = collision::makeSphere(robot.sphereRadius);
  } else {
    checker_ = std::make_unique<collision::RobotCollisionChecker>(*robot.checker);
  }
}

bool LevelValidityChecker::isValid(const ob::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  toConfiguration(layout_, state, base_, q_.data());
  if (sphereRadius_ > 0.0) return world_->firstContact(sphere_, base_) < 0;
  return checker_->isFree(base_, q_.data());
}

std::vector<collision::Contact> LevelValidityChecker::contacts(const ob::State* state) const {
  toConfiguration(layout_, state, base_, q_.data());
  if (sphereRadius_ > 0.0) {
    std::vector<collision::Contact> out;
    const int hit = world_->firstContact(sphere_, base_);
    if (hit >= 0) out.push_back({"sphere", world_->obstacles()[hit].name});
    return out;
  }
  return checker_->contacts(base_, q_.data());
}

collision::DisplacementBound makeDisplacementBound(const LevelRobot& robot) {
  struct Scratch {
    LevelLayout layout;
    collision::RobotReach reach;
    bool sphere;
    Eigen::Isometry3d b1, b2;
    std::vector<double> q1, q2;
  };
  auto s = std::make_shared<Scratch>();
  s->layout = robot.layout;
  s->reach = robot.reach;
  s->sphere = robot.isSphere();
  s->q1.assign(std::max<std::size_t>(1, robot.layout.modelDofs), 0.0);
  s->q2 = s->q1;
  return [s](const ob::State* a, const ob::State* b) {
    toConfiguration(s->layout, a, s->b1, s->q1.data());
    toConfiguration(s->layout, b, s->b2, s->q2.data());
    if (s->sphere) return (s->b1.translation() - s->b2.translation()).norm();
    return collision::maxDisplacement(s->reach, s->b1, s->q1.data(), s->b2, s->q2.data());
  };
}

void wireLevel(const ob::SpaceInformationPtr& si, const LevelRobot& robot, double resolution) {
  si->setStateValidityChecker(std::make_shared<LevelValidityChecker>(si, robot));
  si->setMotionValidator(std::make_shared<collision::DisplacementMotionValidator>(
      si, makeDisplacementBound(robot), resolution));
  si->setup();
}

}  // namespace qmp::problem::detail
