/// @file
/// @brief Certify and retry: one rule for every planner's "solved".
///
/// CertifyingPlanner wraps a planner and is, to OMPL (its Benchmark, its
/// log, SimpleSetup), that planner: the same name, parameters, progress
/// properties, specifications and planner data. Its solve(ptc) is a loop:
///
///  1. the inner planner's solve(ptc);
///  2. an exact path is certified (problem.certify) under the same ptc, so
///     that certification shares the run's time limit;
///  3. a certified path ends the loop (EXACT_SOLUTION);
///  4. a path that fails is removed from the problem definition; the failing
///     segment is handed to the planner if it can drop it
///     (planners::SegmentRejecting: QMP, PRM, LazyPRM), and the planner is
///     asked again, keeping all it has built (its roadmap or tree), with the
///     time that is left. A planner that cannot drop a motion and returns one
///     that failed before is cleared first (it would return it again), then
///     asked again;
///  5. a time limit reached during planning or certification ends the loop
///     with no exact path (TIMEOUT): an uncertified path never counts.
///
/// The time of the whole loop is the time of one solve() call, which is what
/// ompl::tools::Benchmark measures.
#pragma once

#include <cstddef>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ScopedState.h>

#include "qmp/problem/problem.h"

namespace qmp::problem {

/// What the last solve() of a CertifyingPlanner did.
struct CertifyRecord {
  unsigned paths{0};     ///< exact paths the inner planner returned
  unsigned retries{0};   ///< solve() calls of the inner planner after a path failed
  unsigned restarts{0};  ///< of which after clear() (a failed motion came back)
  bool certified{false};  ///< the run ends with a certified path
  /// The last certificate: of the certified path, else of the last path
  /// that failed (its reason), or default when no path was returned.
  Certificate last;
  double certifySeconds{0.0};  ///< time spent certifying, within the solve() time
};

class CertifyingPlanner : public ompl::base::Planner {
 public:
  /// @param inner the planner that plans (on the full robot's space or on
  /// levels whose last is the full robot).
  /// @param certify the problem's certifier; must be set.
  CertifyingPlanner(ompl::base::PlannerPtr inner, Certifier certify);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void clearQuery() override;
  void setup() override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  const ompl::base::PlannerPtr& inner() const { return inner_; }
  const CertifyRecord& record() const { return record_; }
  /// Seconds of each solve() that the inner planner may plan for (<= 0:
  /// until the termination condition). A planner that improves its path until
  /// it is stopped leaves the rest of the run to certification this way.
  void setPlanningTime(double seconds) { planningTime_ = seconds; }

 private:
  /// Hands the failed segment to the planner, or clears a planner that
  /// cannot drop it and brought it back; remembers the motion.
  void reject(const ompl::geometric::PathGeometric& path, std::size_t segment);

  ompl::base::PlannerPtr inner_;
  Certifier certify_;
  CertifyRecord record_;
  double planningTime_{0.0};
  /// The motions that failed in this solve(), by their end states.
  std::vector<std::pair<ompl::base::ScopedState<>, ompl::base::ScopedState<>>> rejected_;
};

}  // namespace qmp::problem
