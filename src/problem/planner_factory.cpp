#include "qmp/problem/planner_factory.h"

#include <algorithm>
#include <exception>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateSpaceTypes.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/quotientspace/QRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Exception.h>

#include "qmp/error.h"
#include "qmp/planners/qmp.h"
#include "qmp/problem/certifying_planner.h"
#include "qmp/problem/limits.h"
#include "qmp/spaces/quotient_space.h"
#include "rejecting_prm.h"

namespace qmp::problem {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::ostringstream out;
  for (std::size_t i = 0; i < names.size(); ++i) out << (i == 0 ? "" : ", ") << names[i];
  return out.str();
}

/// OMPL 1.5's QRRT leaks its quotient spaces and the projected start and
/// goal states (ompl#1309). This subclass owns the former and projects the
/// latter through scoped states; the planning itself is OMPL's.
class OwningQRRT : public og::QRRT {
 public:
  /// MultiQuotient copies `levels`; it takes them by reference only.
  explicit OwningQRRT(std::vector<ob::SpaceInformationPtr>& levels) : og::QRRT(levels, "QRRT") {
    for (og::QuotientSpace* q : quotientSpaces_) owned_.emplace_back(q);
  }

  void setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) override {
    ob::Planner::setProblemDefinition(pdef);
    const auto* goal = dynamic_cast<const ob::GoalState*>(pdef->getGoal().get());
    if (goal == nullptr || pdef->getStartStateCount() == 0)
      throw ompl::Exception("QRRT needs one start state and a GoalState");
    const double threshold = goal->getThreshold();
    quotientSpaces_.back()->setProblemDefinition(pdef);

    const ob::State* start = pdef->getStartState(0);
    const ob::State* goalState = goal->getState();
    for (std::size_t k = quotientSpaces_.size() - 1; k > 0; --k) {
      const ob::SpaceInformationPtr& base = quotientSpaces_[k - 1]->getSpaceInformation();
      ob::ScopedState<> startK(base), goalK(base);
      // qmp's projection, which knows body-point levels (a sphere centred
      // off the base origin, spaces::BodyPointSpace); OMPL's projectQ0 would
      // put the sphere at the origin, where it may not fit.
      const spaces::QuotientSpace quotient(
          quotientSpaces_[k]->getSpaceInformation()->getStateSpace(), base->getStateSpace());
      quotient.project(start, startK.get());
      quotient.project(goalState, goalK.get());
      auto pdefK = std::make_shared<ob::ProblemDefinition>(base);
      pdefK->setStartAndGoalStates(startK.get(), goalK.get(), threshold);  // copies
      quotientSpaces_[k - 1]->setProblemDefinition(pdefK);
      start = pdefK->getStartState(0);
      goalState = pdefK->getGoal()->as<ob::GoalState>()->getState();
    }
  }

 private:
  std::vector<std::unique_ptr<og::QuotientSpace>> owned_;
};

/// Projects onto a few coordinates of the state, read in place through the
/// space's value locations (no copy per call).
class FirstCoordinatesProjection : public ob::ProjectionEvaluator {
 public:
  FirstCoordinatesProjection(const ob::StateSpace* space, unsigned dimension)
      : ob::ProjectionEvaluator(space), dimension_(dimension) {}

  unsigned int getDimension() const override { return dimension_; }

  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    for (unsigned i = 0; i < dimension_; ++i)
      projection[i] = *space_->getValueAddressAtIndex(state, i);
  }

 private:
  unsigned dimension_;
};

unsigned projectionDimension(const ob::StateSpace& space) {
  constexpr unsigned kMaxDimension = 3;  // KPIECE1's grid stays useful up to 3
  const auto values = static_cast<unsigned>(space.getValueLocations().size());
  unsigned dimension = std::min(kMaxDimension, values);
  if (space.isCompound()) {
    const auto* compound = space.as<ob::CompoundStateSpace>();
    if (compound->getSubspaceCount() > 0) {
      const int first = compound->getSubspace(0)->getType();
      if (first == ob::STATE_SPACE_SE2) dimension = std::min(dimension, 2u);  // x, y
      if (first == ob::STATE_SPACE_SE3) dimension = std::min(dimension, 3u);  // x, y, z
    }
  }
  return dimension;
}

/// QRRT (OMPL 1.5) knows the quotients of R^n, SE2 and SE3 compounds but not
/// SO2^n; checking first avoids its leaking half-built constructor.
void checkQrrtSupports(const Problem& problem) {
  for (std::size_t k = 1; k < problem.levels.size(); ++k) {
    const ob::StateSpacePtr& bundle = problem.levels[k].si->getStateSpace();
    const spaces::QuotientSpace quotient(bundle, problem.levels[k - 1].si->getStateSpace());
    const bool so2 = quotient.kind() == spaces::QuotientKind::SO2n_SO2m ||
                     (quotient.kind() == spaces::QuotientKind::Identity &&
                      spaces::describeSpace(*bundle).rfind("SO2", 0) == 0);
    if (so2)
      throw InputError("planner 'qrrt' cannot plan on the levels of problem '" + problem.name +
                       "': OMPL's QRRT does not support the quotient " + quotient.describe());
  }
}

void applyParams(ob::Planner& planner, const std::string& name,
                 const std::map<std::string, std::string>& params) {
  ob::ParamSet& set = planner.params();
  // A preset (QMP's `mode`) goes first, so that the other parameters given
  // with it change it.
  std::vector<std::pair<std::string, std::string>> ordered;
  const auto preset = params.find("mode");
  if (preset != params.end()) ordered.push_back(*preset);
  for (const auto& entry : params)
    if (entry.first != "mode") ordered.push_back(entry);
  for (const auto& [key, value] : ordered) {
    if (!set.hasParam(key)) {
      std::vector<std::string> known;
      set.getParamNames(known);
      throw InputError("planner '" + name + "' has no parameter '" + key + "' (known: " +
                       (known.empty() ? std::string("none") : joinNames(known)) + ")");
    }
    bool accepted = false;
    std::string why;
    try {
      accepted = set.setParam(key, value);
    } catch (const InputError& e) {  // it names the parameter and its range
      throw InputError("planner '" + name + "': " + e.what());
    } catch (const std::exception& e) {
      why = std::string(": ") + e.what();
    }
    if (!accepted)
      throw InputError("planner '" + name + "': invalid value '" + value + "' for parameter '" +
                       key + "'" + why);
  }
}

/// OMPL's RRTConnect, which can also count its trees.
class CountedRRTConnect : public og::RRTConnect {
 public:
  using og::RRTConnect::RRTConnect;
  /// As getPlannerData counts: every motion a vertex, an edge to each
  /// parent, and the edge that joined the trees.
  std::pair<std::size_t, std::size_t> size() const {
    std::size_t vertices = 0, edges = 0;
    std::vector<Motion*> motions;
    for (const TreeData& tree : {tStart_, tGoal_}) {
      if (!tree) continue;
      tree->list(motions);
      vertices += motions.size();
      for (const Motion* m : motions) edges += m->parent != nullptr ? 1 : 0;
    }
    if (connectionPoint_.first != nullptr && connectionPoint_.second != nullptr) ++edges;
    return {vertices, edges};
  }
};

ob::PlannerPtr makeBare(const std::string& name, const Problem& problem,
                        const PlannerOptions& options) {
  const ob::SpaceInformationPtr& full = problem.full();
  if (name == "qmp" || name == "qmpstar") {
    auto qmp = name == "qmp" ? std::make_shared<qmp::planners::QMP>(problem.levelSpaces())
                             : std::make_shared<qmp::planners::QMPstar>(problem.levelSpaces());
    qmp::planners::QMPSettings settings = qmp->settings();
    settings.epsilon = problem.epsilon;
    qmp->setSettings(settings);
    if (options.seed) qmp->setSeed(omplSeed(*options.seed));
    // QMP returns only certified paths: a segment that fails the fine
    // re-check leaves the roadmap and the search goes on. Under certify and
    // retry, the wrapper does this, as for every planner.
    if (problem.certify && !options.certifyAndRetry) {
      qmp->setPathCertifier([certify = problem.certify](const ompl::geometric::PathGeometric& p,
                                                        const std::function<bool()>& stop) {
        const Certificate c = certify(p, stop);
        if (c.stopped) return qmp::planners::kCertificationStopped;
        return c.valid ? -1 : std::max(c.segment, 0);
      });
    }
    return qmp;
  }
  if (name == "prm") return std::make_shared<detail::RejectingPRM>(full);
  if (name == "lazyprm") return std::make_shared<detail::RejectingLazyPRM>(full);
  if (name == "prmstar") return std::make_shared<og::PRMstar>(full);
  if (name == "rrtstar") return std::make_shared<og::RRTstar>(full);
  if (name == "rrtconnect") return std::make_shared<CountedRRTConnect>(full);
  if (name == "est") return std::make_shared<og::EST>(full);
  if (name == "kpiece") {
    if (!full->isSetup()) full->setup();
    ensureDefaultProjection(full->getStateSpace());
    return std::make_shared<og::KPIECE1>(full);
  }
  if (name == "qrrt") {
    checkQrrtSupports(problem);
    try {
      std::vector<ob::SpaceInformationPtr> levels = problem.levelSpaces();
      return std::make_shared<OwningQRRT>(levels);
    } catch (const ompl::Exception& e) {
      throw InputError("planner 'qrrt' cannot plan on the levels of problem '" + problem.name +
                       "': " + e.what());
    }
  }
  throw InputError("unknown planner '" + name + "' (known: " + joinNames(plannerNames()) + ")");
}

}  // namespace

std::vector<std::string> plannerNames() {
  return {"qmp",    "prm",  "lazyprm", "rrtconnect", "est",
          "kpiece", "qrrt", "qmpstar", "prmstar",    "rrtstar"};
}

double planningTime(double limit) {
  return limit - std::min(0.5 * limit, std::max(0.1 * limit, 0.5));
}

bool runsToTimeLimit(const ob::Planner& planner) {
  if (const auto* wrapper = dynamic_cast<const CertifyingPlanner*>(&planner))
    return runsToTimeLimit(*wrapper->inner());
  if (const auto* qmp = dynamic_cast<const qmp::planners::QMP*>(&planner))
    return qmp->starStrategy();
  return dynamic_cast<const og::PRMstar*>(&planner) != nullptr ||
         dynamic_cast<const og::RRTstar*>(&planner) != nullptr;
}

void ensureDefaultProjection(const ob::StateSpacePtr& space) {
  if (space->hasDefaultProjection()) return;
  const unsigned dimension = projectionDimension(*space);
  if (dimension == 0) return;  // nothing to project onto; KPIECE1 will say so
  space->registerDefaultProjection(
      std::make_shared<FirstCoordinatesProjection>(space.get(), dimension));
}

std::optional<std::pair<std::size_t, std::size_t>> graphSize(const ob::PlannerPtr& planner) {
  if (const auto prm = std::dynamic_pointer_cast<og::PRM>(planner))
    return std::make_pair(std::size_t{prm->milestoneCount()}, std::size_t{2 * prm->edgeCount()});
  if (const auto lazy = std::dynamic_pointer_cast<og::LazyPRM>(planner))
    return std::make_pair(std::size_t{lazy->milestoneCount()}, std::size_t{2 * lazy->edgeCount()});
  if (const auto rrt = std::dynamic_pointer_cast<CountedRRTConnect>(planner)) return rrt->size();
  return std::nullopt;
}

ob::PlannerPtr makePlanner(const std::string& name, const Problem& problem,
                           const PlannerOptions& options) {
  if (problem.levels.empty() || !problem.full())
    throw InputError("problem '" + problem.name + "' has no levels to plan on");
  ob::PlannerPtr planner = makeBare(name, problem, options);
  applyParams(*planner, name, options.params);
  if (options.certifyAndRetry && problem.certify)
    return std::make_shared<CertifyingPlanner>(std::move(planner), problem.certify);
  return planner;
}

}  // namespace qmp::problem
