#include "level_robot.h"

#include <algorithm>
#include <cmath>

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

// The level's coordinates of its dofs (R^m part), or null for none.
const double* levelDofValues(const LevelLayout& layout, const ob::State* s) {
  if (!layout.hasJoints()) return nullptr;
  return layout.base == LevelLayout::Base::Fixed
             ? s->as<ob::RealVectorStateSpace::StateType>()->values
             : jointPart(layout, s);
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

Eigen::Isometry3d basePose(const LevelLayout& layout, const ob::State* s) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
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
  return base;
}

void toConfiguration(const LevelLayout& layout, const ob::State* s, Eigen::Isometry3d& base,
                     double* q) {
  base = basePose(layout, s);
  std::copy(layout.rest.begin(), layout.rest.end(), q);
  const double* v = levelDofValues(layout, s);
  if (v == nullptr) return;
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
      checker_(robot.isSphere() ? nullptr : robot.checker),
      scratch_([dofs = std::max<std::size_t>(1, robot.layout.modelDofs),
                checker = robot.isSphere() ? nullptr : robot.checker] {
        Scratch s;
        s.base.setIdentity();
        s.q.assign(dofs, 0.0);
        if (checker)
          s.poses =
              std::make_unique<collision::RobotCollisionChecker::Scratch>(checker->makeScratch());
        return s;
      }) {
  if (robot.isSphere()) sphere_ = collision::makeSphere(robot.sphereRadius);
}

bool LevelValidityChecker::isValid(const ob::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  Scratch& s = scratch_.local();
  toConfiguration(layout_, state, s.base, s.q.data());
  if (sphereRadius_ > 0.0) return world_->firstContact(sphere_, s.base) < 0;
  return checker_->isFree(s.base, s.q.data(), *s.poses);
}

std::vector<collision::Contact> LevelValidityChecker::contacts(const ob::State* state) const {
  Scratch& s = scratch_.local();
  toConfiguration(layout_, state, s.base, s.q.data());
  if (sphereRadius_ > 0.0) {
    std::vector<collision::Contact> out;
    const int hit = world_->firstContact(sphere_, s.base);
    if (hit >= 0) out.push_back({"sphere", world_->obstacles()[hit].name});
    return out;
  }
  return checker_->contacts(s.base, s.q.data(), *s.poses);
}

collision::DisplacementBound makeDisplacementBound(const LevelRobot& robot) {
  // Only the level's own dofs differ between two states (the rest are the
  // same fixed values), so D sums over those; it equals maxDisplacement of
  // the two full configurations.
  struct Bound {
    LevelLayout layout;
    collision::RobotReach reach;
    bool sphere;
  };
  auto c = std::make_shared<const Bound>(Bound{robot.layout, robot.reach, robot.isSphere()});
  return [c](const ob::State* a, const ob::State* b) {
    const Eigen::Isometry3d b1 = basePose(c->layout, a);
    const Eigen::Isometry3d b2 = basePose(c->layout, b);
    if (c->sphere) return (b1.translation() - b2.translation()).norm();
    double d = collision::baseDisplacement(c->reach, b1, b2);
    const double* v1 = levelDofValues(c->layout, a);
    const double* v2 = levelDofValues(c->layout, b);
    for (std::size_t i = 0; v1 != nullptr && i < c->layout.dofs.size(); ++i) {
      d += c->reach.dofReach[static_cast<std::size_t>(c->layout.dofs[i])] * std::abs(v2[i] - v1[i]);
    }
    return d;
  };
}

void wireLevel(const ob::SpaceInformationPtr& si, const LevelRobot& robot, double resolution) {
  si->setStateValidityChecker(std::make_shared<LevelValidityChecker>(si, robot));
  si->setMotionValidator(std::make_shared<collision::DisplacementMotionValidator>(
      si, makeDisplacementBound(robot), resolution));
  si->setup();
}

}  // namespace qmp::problem::detail
