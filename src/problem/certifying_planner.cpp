#include "qmp/problem/certifying_planner.h"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <utility>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "qmp/planners/segment_rejecting.h"

namespace qmp::problem {

namespace ob = ompl::base;
namespace og = ompl::geometric;

CertifyingPlanner::CertifyingPlanner(ob::PlannerPtr inner, Certifier certify)
    : ob::Planner(inner ? inner->getSpaceInformation() : nullptr,
                  inner ? inner->getName() : std::string("CertifyingPlanner")),
      inner_(std::move(inner)),
      certify_(std::move(certify)) {
  if (!inner_) throw std::invalid_argument("CertifyingPlanner needs a planner");
  if (!certify_) throw std::invalid_argument("CertifyingPlanner needs a certifier");
  specs_ = inner_->getSpecs();
  params().include(inner_->params());
  for (const auto& [name, property] : inner_->getPlannerProgressProperties())
    addPlannerProgressProperty(name, property);
}

void CertifyingPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  inner_->setProblemDefinition(pdef);
}

void CertifyingPlanner::setup() {
  if (!inner_->isSetup()) inner_->setup();
  ob::Planner::setup();
}

void CertifyingPlanner::clear() {
  ob::Planner::clear();
  inner_->clear();
  rejected_.clear();
  record_ = CertifyRecord{};
}

void CertifyingPlanner::clearQuery() {
  ob::Planner::clear();  // the input states only; Planner::clearQuery() would call clear()
  inner_->clearQuery();
}

void CertifyingPlanner::getPlannerData(ob::PlannerData& data) const {
  inner_->getPlannerData(data);
}

void CertifyingPlanner::reject(const og::PathGeometric& path, std::size_t segment) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  const ob::State* a = path.getState(segment);
  const ob::State* b = path.getState(segment + 1);
  bool before = false;
  for (const auto& [x, y] : rejected_)
    if ((si->equalStates(x.get(), a) && si->equalStates(y.get(), b)) ||
        (si->equalStates(x.get(), b) && si->equalStates(y.get(), a)))
      before = true;
  // A planner that drops the motion drops it again should it add it anew.
  auto* rejecting = dynamic_cast<planners::SegmentRejecting*>(inner_.get());
  const bool dropped = rejecting != nullptr && rejecting->rejectSolutionSegment(path, segment);
  if (!dropped && before) {
    OMPL_INFORM("%s: a motion that failed certification came back; starting afresh",
                getName().c_str());
    inner_->clear();
    rejected_.clear();
    ++record_.restarts;
    return;
  }
  if (!before) {
    rejected_.emplace_back(ob::ScopedState<>(si), ob::ScopedState<>(si));
    si->copyState(rejected_.back().first.get(), a);
    si->copyState(rejected_.back().second.get(), b);
  }
}

ob::PlannerStatus CertifyingPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  record_ = CertifyRecord{};
  const ob::ProblemDefinitionPtr& pdef = getProblemDefinition();
  const Certifier::Stop stop = [&ptc] { return ptc(); };
  const ob::PlannerTerminationCondition planning =
      planningTime_ > 0.0 ? ob::plannerOrTerminationCondition(
                                ptc, ob::timedPlannerTerminationCondition(planningTime_))
                          : ptc;
  while (true) {
    const ob::PlannerStatus status = inner_->solve(planning);
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return status;
    ++record_.paths;
    const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
    if (!path) {
      record_.last = Certificate{false, 0.0, 0, "no geometric path"};
      pdef->clearSolutionPaths();
      return ob::PlannerStatus::ABORT;
    }
    const auto started = std::chrono::steady_clock::now();
    record_.last = certify_(*path, stop);
    record_.certifySeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (record_.last.valid) {
      record_.certified = true;
      return status;
    }
    pdef->clearSolutionPaths();
    if (record_.last.stopped || ptc()) return ob::PlannerStatus::TIMEOUT;
    if (record_.last.segment < 0 ||
        static_cast<std::size_t>(record_.last.segment) + 1 >= path->getStateCount())
      return ob::PlannerStatus::ABORT;  // nothing a planner could drop
    OMPL_INFORM("%s: the path failed certification (%s); planning on", getName().c_str(),
                record_.last.reason.c_str());
    reject(*path, static_cast<std::size_t>(record_.last.segment));
    ++record_.retries;
  }
}

}  // namespace qmp::problem
