#include "qmp/problem/state_check.h"

#include "level_robot.h"
#include "qmp/collision/robot_checker.h"

namespace qmp::problem {

std::string stateProblem(const ompl::base::SpaceInformation& si, const ompl::base::State* state) {
  if (!si.satisfiesBounds(state)) return "outside the bounds of the base or the joint limits";
  const auto* checker =
      dynamic_cast<const detail::LevelValidityChecker*>(si.getStateValidityChecker().get());
  if (checker != nullptr) {
    const auto contacts = checker->contacts(state);
    if (!contacts.empty()) {
      std::string why = "in collision: " + collision::describe(contacts.front());
      if (contacts.size() > 1) why += " (and " + std::to_string(contacts.size() - 1) + " more)";
      return why;
    }
  }
  if (!si.isValid(state)) return "in collision";
  return {};
}

}  // namespace qmp::problem
