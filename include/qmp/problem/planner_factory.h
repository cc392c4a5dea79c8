/// @file
/// @brief Makes a planner by its command-line name for a wired Problem.
///
/// The one place where a planner is chosen by a string, so that the CLI and
/// the benchmarks agree on the names. QMP, QMP* and QRRT plan on the problem's
/// levels M_1 ... M_K; every other planner plans on the full robot's
/// SpaceInformation (problem.full()), the same object as QMP's last level,
/// so all planners share one validity checker and one motion validator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/Planner.h>

#include "qmp/problem/problem.h"

namespace qmp::problem {

struct PlannerOptions {
  /// Reseeds planners that own their RNG (QMP). The other planners draw
  /// from ompl::RNG, which the caller seeds before building the problem.
  std::optional<std::uint_fast32_t> seed;
  /// Parameter overrides, set through the planner's ompl::base::ParamSet
  /// after the problem's defaults (QMP's epsilon = problem.epsilon).
  std::map<std::string, std::string> params;
  /// Certify and retry (certifying_planner.h): the planner comes wrapped in
  /// a CertifyingPlanner with the problem's certifier, the same rule for
  /// every planner (QMP then has no path certifier of its own). Unset, or
  /// for a problem without a certifier, the bare planner is returned; QMP
  /// then certifies its own paths with the problem's certifier.
  bool certifyAndRetry{false};
};

/// qmp, prm, lazyprm, rrtconnect, est, kpiece, qrrt, then the optimizing
/// ones: qmpstar (QMP*), prmstar (OMPL's PRM*), rrtstar (OMPL's RRT*).
std::vector<std::string> plannerNames();

/// Whether `planner` plans until its termination condition rather than to
/// its first path (QMP*, PRM*, RRT*: with the default objective, whose
/// threshold no path meets, they improve their path until the time is up).
bool runsToTimeLimit(const ompl::base::Planner& planner);

/// How long such a planner plans within a query's time limit of `limit`
/// seconds, in qmp plan and in qmp bench: the rest, a tenth of the limit but
/// at least 0.5 s (and at most half the limit), is left for the overshoot of
/// its last step and the certification (and simplification) of its path.
double planningTime(double limit);

/// Vertices and edges of the planner's graph without copying it
/// (getPlannerData takes about 5 us a vertex: 0.13 s after a 1 s PRM run),
/// for the planners that can tell: PRM and LazyPRM (all their milestones,
/// also those without an edge, which PlannerData leaves out; each
/// undirected edge twice, as PlannerData holds it) and makePlanner's
/// RRTConnect (what PlannerData holds). Nothing for the others.
std::optional<std::pair<std::size_t, std::size_t>> graphSize(const ompl::base::PlannerPtr& planner);

/// @throws InputError for an unknown planner name, an unknown parameter or
/// a value the parameter rejects (the message lists the known ones), or
/// levels the planner cannot plan on (QRRT supports fewer quotients).
ompl::base::PlannerPtr makePlanner(const std::string& name, const Problem& problem,
                                   const PlannerOptions& options = {});

/// Registers a default projection on `space` if it has none, so that
/// projection-based planners (KPIECE1) run on compound spaces: the base
/// position for SE2/SE3-led compounds, else the first (at most 3) coordinates.
/// The space must be set up.
void ensureDefaultProjection(const ompl::base::StateSpacePtr& space);

}  // namespace qmp::problem
