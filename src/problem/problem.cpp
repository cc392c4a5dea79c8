#include "qmp/problem/problem.h"

#include <sstream>

#include "qmp/error.h"

namespace qmp::problem {

namespace {

ompl::base::ScopedState<> stateFromReals(const Problem& problem, const std::vector<double>& reals,
                                         const char* field) {
  if (problem.levels.empty())
    throw InputError("problem " + problem.name + ": no levels, so no " + field + " state");
  const ompl::base::StateSpacePtr& space = problem.full()->getStateSpace();
  // Value locations exist once the space is set up (every level's si is).
  const std::size_t expected = space->getValueLocations().size();
  if (reals.size() != expected) {
    std::ostringstream msg;
    msg << "problem " << problem.name << ": field '" << field << "' has " << reals.size()
        << " values, the full robot's space " << space->getName() << " needs " << expected;
    throw InputError(msg.str());
  }
  ompl::base::ScopedState<> state(space);
  space->copyFromReals(state.get(), reals);
  return state;
}

}  // namespace

const char* kindName(Level::Kind kind) {
  switch (kind) {
    case Level::Kind::Builtin:
      return "builtin";
    case Level::Kind::Sphere:
      return "sphere";
    case Level::Kind::Disk:
      return "disk";
    case Level::Kind::Subset:
      return "subset";
    case Level::Kind::Urdf:
      return "urdf";
    case Level::Kind::Full:
      return "full";
  }
  return "unknown";
}

std::vector<ompl::base::SpaceInformationPtr> Problem::levelSpaces() const {
  std::vector<ompl::base::SpaceInformationPtr> spaces;
  spaces.reserve(levels.size());
  for (const auto& level : levels) spaces.push_back(level.si);
  return spaces;
}

ompl::base::ScopedState<> Problem::startState() const {
  return stateFromReals(*this, start, "start");
}

ompl::base::ScopedState<> Problem::goalState() const { return stateFromReals(*this, goal, "goal"); }

}  // namespace qmp::problem
