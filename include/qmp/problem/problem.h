/// @file
/// @brief A planning problem, fully wired: levels, start, goal, certifier.
///
/// problem/ is the one layer that wires the others: it builds each level's
/// SpaceInformation with the validity checker of its nested robot, and
/// hands the planners nothing but OMPL objects.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <Eigen/Geometry>

namespace qmp::robot {
struct Model;
}
namespace qmp::collision {
class World;
}

namespace qmp::problem {

/// One level M_k: the nested robot's name, and its space with its checker.
struct Level {
  /// What the nested robot is: the level kinds of a problem file (a sphere
  /// level of a planar base is a Disk), or Builtin for the analytic problems.
  enum class Kind { Builtin, Sphere, Disk, Subset, Urdf, Full };

  std::string name;
  ompl::base::SpaceInformationPtr si;
  std::string description;  ///< the nested robot, e.g. "sphere r=0.12 m at link 'body'"
  double resolution{0.0};   ///< motion-check resolution (metres of displacement)
  Kind kind{Kind::Builtin};
  /// The nesting check of this level inside the next one, in words (the
  /// same line as its notice); empty for the last level or when unchecked.
  std::string nesting;
};

/// "builtin", "sphere", "disk", "subset", "urdf" or "full".
const char* kindName(Level::Kind kind);

/// The result of certifying a path.
struct Certificate {
  bool valid{false};
  double resolution{0.0};  ///< metres of largest robot-point displacement; 0: exact
  std::size_t checks{0};
  std::string reason;  ///< empty when valid: which segment failed and why
  int segment{-1};     ///< index of the first failing segment, -1 if none
  /// Certification was stopped (its stop condition held) before it could
  /// decide; `valid` is false and `reason` says so.
  bool stopped{false};
};

/// Re-checks a path of the full robot; optionally stops between segments
/// once `stop` returns true (a time limit). Holds any callable taking a
/// path, so that a plain `Certificate(const PathGeometric&)` function can
/// be assigned; those run to the end whatever `stop` says.
class Certifier {
 public:
  using Path = ompl::geometric::PathGeometric;
  using Stop = std::function<bool()>;
  using Stoppable = std::function<Certificate(const Path&, const Stop&)>;

  Certifier() = default;
  Certifier(std::nullptr_t) {}
  template <class F, class = std::enable_if_t<std::is_invocable_r_v<Certificate, F, const Path&> &&
                                              !std::is_same_v<std::decay_t<F>, Certifier>>>
  Certifier(F f) : fn_([f = std::move(f)](const Path& path, const Stop&) { return f(path); }) {}
  /// A certifier that honours `stop`.
  static Certifier stoppable(Stoppable fn) {
    Certifier c;
    c.fn_ = std::move(fn);
    return c;
  }

  Certificate operator()(const Path& path) const { return fn_(path, Stop{}); }
  Certificate operator()(const Path& path, const Stop& stop) const { return fn_(path, stop); }
  explicit operator bool() const { return static_cast<bool>(fn_); }

 private:
  Stoppable fn_;
};

/// What a viewer needs to draw a problem built from a file: the robot, the
/// world, and forward kinematics from the full robot's coordinates.
struct Scene {
  std::shared_ptr<const robot::Model> model;
  std::shared_ptr<const collision::World> world;
  /// World pose of every link of `model` for a full-robot state given as
  /// reals (the order of Problem::start).
  std::function<void(const std::vector<double>& reals, std::vector<Eigen::Isometry3d>& poses)>
      linkPoses;
  /// For each level, the link whose position draws its roadmap (the root
  /// link for sphere and base levels, the last link a level moves otherwise).
  std::vector<int> levelLink;
};

struct Problem {
  std::string name;
  std::vector<Level> levels;  ///< coarse to fine; levels.back() is the full robot
  /// Start and goal of the full robot, in the order of
  /// StateSpace::copyFromReals of levels.back().si.
  std::vector<double> start, goal;
  /// Names of the full robot's coordinates (same order as start/goal).
  std::vector<std::string> coordinateNames;
  /// Defaults for the planners' heuristics on this problem.
  double epsilon{0.01};  ///< 0.01 free-floating, 0.1 fixed-base (paper)
  double delta{1.2};     ///< clearance inflation of the sphere/disk level, if any
  /// Re-checks a path of the full robot at a fine resolution (metres).
  Certifier certify;
  /// The full robot's space with motions checked at the certificate's
  /// resolution (null if the problem has none), for work whose result must
  /// pass `certify`, such as path simplification.
  ompl::base::SpaceInformationPtr certificateSi;
  /// What a user should know: chosen levels, the nesting check, defaults.
  std::vector<std::string> notices;
  /// The problem file this came from (empty for a built-in problem).
  std::string sourcePath;
  /// Planner settings from the problem file (name empty if none given).
  std::string plannerName;
  double timeLimit{0.0};  ///< 0: not given
  std::optional<std::uint64_t> seed;
  std::map<std::string, std::string> plannerParameters;
  /// Set for problems built from files; null for the analytic built-ins.
  std::shared_ptr<const Scene> scene;

  const ompl::base::SpaceInformationPtr& full() const { return levels.back().si; }
  std::vector<ompl::base::SpaceInformationPtr> levelSpaces() const;
  ompl::base::ScopedState<> startState() const;
  ompl::base::ScopedState<> goalState() const;
};

}  // namespace qmp::problem
