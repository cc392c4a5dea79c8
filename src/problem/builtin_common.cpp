#include <algorithm>
#include <cmath>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <boost/math/constants/constants.hpp>

#include "builtin_detail.h"
#include "qmp/problem/certify.h"

namespace qmp::problem::detail {

namespace ob = ompl::base;

NestedRobotChecker::NestedRobotChecker(const ob::SpaceInformationPtr& si, FreeTest isFree)
    : ob::StateValidityChecker(si), isFree_(std::move(isFree)) {}

bool NestedRobotChecker::isValid(const ob::State* state) const {
  return si_->satisfiesBounds(state) && isFree_(state);
}

namespace {

ob::SpaceInformationPtr makeSpaceInformation(const BuiltinLevel& spec, double resolution) {
  auto si = std::make_shared<ob::SpaceInformation>(spec.space);
  si->setStateValidityChecker(std::make_shared<NestedRobotChecker>(si, spec.makeFreeTest()));
  si->setMotionValidator(
      std::make_shared<collision::DisplacementMotionValidator>(si, spec.bound, resolution));
  si->setup();
  return si;
}

}  // namespace

Level makeLevel(const BuiltinLevel& spec) {
  Level level;
  level.name = spec.name;
  level.si = makeSpaceInformation(spec, spec.resolution);
  level.description = spec.description;
  level.resolution = spec.resolution;
  return level;
}

Certifier makeBuiltinCertifier(const BuiltinLevel& full, double fineResolution) {
  return makeCertifier(makeSpaceInformation(full, fineResolution));
}

std::string describeInflatedDisk(const std::string& shape, double inscribed, double delta) {
  std::ostringstream out;
  out << shape << " r=" << inscribed * delta << " m (" << inscribed << " m x delta " << delta
      << ")";
  return out.str();
}

void addInflationNotice(Problem& problem, const std::string& shape, double inscribed,
                        double delta) {
  if (delta <= 1.0) return;
  std::ostringstream note;
  note << "level 1: the " << shape << " sticks out of the full robot by up to "
       << inscribed * (delta - 1.0) << " m (inscribed radius " << inscribed
       << " m); delta = " << delta
       << " inflates it on purpose (heuristic c), trading completeness for clearance";
  problem.notices.push_back(note.str());
}

double angleDifference(double a, double b) {
  constexpr double pi = boost::math::constants::pi<double>();
  double d = std::fmod(b - a, 2.0 * pi);
  if (d > pi) d -= 2.0 * pi;
  if (d < -pi) d += 2.0 * pi;
  return d;
}

collision::DisplacementBound se2Bound(double radius) {
  return [radius](const ob::State* s1, const ob::State* s2) {
    const auto* a = s1->as<ob::SE2StateSpace::StateType>();
    const auto* b = s2->as<ob::SE2StateSpace::StateType>();
    return std::hypot(b->getX() - a->getX(), b->getY() - a->getY()) +
           radius * std::abs(angleDifference(a->getYaw(), b->getYaw()));
  };
}

collision::DisplacementBound se3Bound(double radius) {
  return [radius](const ob::State* s1, const ob::State* s2) {
    const auto* a = s1->as<ob::SE3StateSpace::StateType>();
    const auto* b = s2->as<ob::SE3StateSpace::StateType>();
    const auto& qa = a->rotation();
    const auto& qb = b->rotation();
    // OMPL's SO3 distance is half the rotation angle; slerp turns by the full one.
    const double dot = std::abs(qa.x * qb.x + qa.y * qb.y + qa.z * qb.z + qa.w * qb.w);
    const double angle = 2.0 * std::acos(std::min(1.0, dot));
    const double dx = b->getX() - a->getX(), dy = b->getY() - a->getY(), dz = b->getZ() - a->getZ();
    return std::sqrt(dx * dx + dy * dy + dz * dz) + radius * angle;
  };
}

collision::DisplacementBound euclideanBound(unsigned dimension) {
  return [dimension](const ob::State* s1, const ob::State* s2) {
    const double* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    double sum = 0.0;
    for (unsigned i = 0; i < dimension; ++i) sum += (b[i] - a[i]) * (b[i] - a[i]);
    return std::sqrt(sum);
  };
}

}  // namespace qmp::problem::detail
