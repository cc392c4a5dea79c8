#include "qmp/problem/certify.h"

#include <memory>
#include <sstream>

#include "qmp/collision/motion_validator.h"
#include "qmp/spaces/motion_stop.h"

namespace qmp::problem {
namespace ob = ompl::base;

Certifier makeCertifier(ob::SpaceInformationPtr fine) {
  auto validator = std::dynamic_pointer_cast<const collision::DisplacementMotionValidator>(
      fine->getMotionValidator());
  if (!validator) throw std::logic_error("makeCertifier needs a DisplacementMotionValidator");
  return Certifier::stoppable(
      [fine, validator](const ompl::geometric::PathGeometric& path, const Certifier::Stop& stop) {
        const auto& space = fine->getStateSpace();
        const auto& pathSpace = path.getSpaceInformation()->getStateSpace();
        if (pathSpace->getDimension() != space->getDimension() ||
            pathSpace->getType() != space->getType()) {
          Certificate wrong;
          wrong.resolution = validator->resolution();
          wrong.reason = "the path is not in the full robot's space";
          return wrong;
        }
        // A long segment ends at the stop too, not only between segments.
        const spaces::StopScope scope({fine}, stop);
        Certificate c = walkPath(
            path, stop, [&](const ob::State* state) { return fine->isValid(state); },
            [&](const ob::State* a, const ob::State* b, std::size_t& checks, std::string& failure) {
              checks += validator->steps(a, b);
              std::pair<ob::State*, double> lastValid{nullptr, 0.0};
              if (validator->checkMotion(a, b, lastValid)) return true;
              std::ostringstream msg;
              msg << "collides at fraction " << lastValid.second << " of its length";
              failure = msg.str();
              return false;
            });
        c.resolution = validator->resolution();
        return c;
      });
}

Certificate walkPath(const ompl::geometric::PathGeometric& path, const Certifier::Stop& stop,
                     const std::function<bool(const ob::State*)>& stateValid,
                     const SegmentCheck& segmentValid) {
  Certificate c;
  if (path.getStateCount() == 0) {
    c.reason = "the path has no states";
    return c;
  }
  ++c.checks;
  if (!stateValid(path.getState(0))) {
    c.reason = "state 0 is invalid";
    c.segment = 0;
    return c;
  }
  std::string failure;
  const auto stopped = [&](std::size_t i) {
    std::ostringstream msg;
    msg << "stopped by the time limit after " << i << " of " << path.getStateCount() - 1
        << " segments";
    c.reason = msg.str();
    c.stopped = true;
    return c;
  };
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    if (stop && stop()) return stopped(i);
    if (!segmentValid(path.getState(i), path.getState(i + 1), c.checks, failure)) {
      // A segment check that the stop cut short decides nothing.
      if (stop && stop()) return stopped(i);
      std::ostringstream msg;
      msg << "segment " << i << " (state " << i << " -> " << i + 1 << ") " << failure;
      c.reason = msg.str();
      c.segment = static_cast<int>(i);
      return c;
    }
  }
  c.valid = true;
  return c;
}

}  // namespace qmp::problem
