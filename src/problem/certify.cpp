#include "qmp/problem/certify.h"

#include <memory>
#include <sstream>

#include "qmp/collision/motion_validator.h"

namespace qmp::problem {
namespace ob = ompl::base;

Certifier makeCertifier(ob::SpaceInformationPtr fine) {
  auto validator = std::dynamic_pointer_cast<const collision::DisplacementMotionValidator>(
      fine->getMotionValidator());
  if (!validator) throw std::logic_error("makeCertifier needs a DisplacementMotionValidator");
  return Certifier::stoppable(
      [fine, validator](const ompl::geometric::PathGeometric& path, const Certifier::Stop& stop) {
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
          if (stop && stop()) {
            std::ostringstream msg;
            msg << "stopped by the time limit after " << i << " of " << path.getStateCount() - 1
                << " segments";
            c.reason = msg.str();
            c.stopped = true;
            return c;
          }
          const ob::State* a = path.getState(i);
          const ob::State* b = path.getState(i + 1);
          c.checks += validator->steps(a, b);
          std::pair<ob::State*, double> lastValid{nullptr, 0.0};
          if (!validator->checkMotion(a, b, lastValid)) {
            std::ostringstream msg;
            msg << "segment " << i << " (state " << i << " -> " << i + 1
                << ") collides at fraction " << lastValid.second << " of its length";
            c.reason = msg.str();
            c.segment = static_cast<int>(i);
            return c;
          }
        }
        c.valid = true;
        return c;
      });
}

}  // namespace qmp::problem
