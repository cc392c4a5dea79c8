#include "qmp/problem/certify.h"

#include <memory>
#include <sstream>

#include "qmp/collision/motion_validator.h"

namespace qmp::problem {
namespace ob = ompl::base;

std::function<Certificate(const ompl::geometric::PathGeometric&)> makeCertifier(
    ob::SpaceInformationPtr fine) {
  auto validator = std::dynamic_pointer_cast<const collision::DisplacementMotionValidator>(
      fine->getMotionValidator());
  if (!validator) throw std::logic_error("makeCertifier needs a DisplacementMotionValidator");
  return [fine, validator](const ompl::geometric::PathGeometric& path) {
    Certificate c;
    c.resolution = validator->resolution();
    const auto& space = fine->getStateSpace();
    const auto& pathSpace = path.getSpaceInformation()->getStateSpace();
    if (pathSpace->getDimension() != space->getDimension() ||
        pathSpace->getType() != space->getType()) {
      c.reason = "the path is not in the full robot's space";
      return c;
    }
    if (path.getStateCount() == 0) {
      c.reason = "the path has no states";
      return c;
    }
    ++c.checks;
    if (!fine->isValid(path.getState(0))) {
      c.reason = "state 0 is invalid";
      c.segment = 0;
      return c;
    }
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
      const ob::State* a = path.getState(i);
      const ob::State* b = path.getState(i + 1);
      c.checks += validator->steps(a, b);
      std::pair<ob::State*, double> lastValid{nullptr, 0.0};
      if (!validator->checkMotion(a, b, lastValid)) {
        std::ostringstream msg;
        msg << "segment " << i << " (state " << i << " -> " << i + 1 << ") collides at fraction "
            << lastValid.second << " of its length";
        c.reason = msg.str();
        c.segment = static_cast<int>(i);
        return c;
      }
    }
    c.valid = true;
    return c;
  };
}

}  // namespace qmp::problem
