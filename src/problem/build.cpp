#include "qmp/problem/build.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include <ompl/base/spaces/SE3StateSpace.h>

#include "auto_levels.h"
#include "build_geometry.h"
#include "level_robot.h"
#include "qmp/collision/geometry.h"
#include "qmp/collision/robot_geometry.h"
#include "qmp/error.h"
#include "qmp/problem/certify.h"
#include "qmp/problem/spec_cfg.h"
#include "qmp/problem/spec_yaml.h"
#include "qmp/problem/state_check.h"
#include "qmp/robot/package_path.h"
#include "qmp/robot/srdf.h"
#include "qmp/robot/subset.h"
#include "qmp/robot/urdf.h"
#include "qmp/spaces/quotient_space.h"
#include "validate_limits.h"

namespace qmp::problem {
namespace ob = ompl::base;
using detail::LevelLayout;
using detail::LevelRobot;

namespace {

/// Parts shorter than this are resolved at this step: the certificate's
/// resolution, so that a mesh with a zero-thickness sliver cannot make the
/// motion checks take forever.
constexpr double kMinResolution = 0.002;
std::string fileOf(const ProblemSpec& spec) {
  return std::filesystem::path(spec.sourcePath).filename().string();
}

[[noreturn]] void fail(const ProblemSpec& spec, const std::string& field, const std::string& what) {
  throw InputError(fileOf(spec) + ": " + field + ": " + what);
}

/// Runs `load`; an InputError it throws (from a file that `field` names,
/// such as a URDF or a mesh) is rethrown as one line that starts with the
/// problem file and `field`, and names `file` if the message does not yet.
template <class Load>
auto inField(const ProblemSpec& spec, const std::string& field, const std::string& file,
             Load&& load) -> decltype(load()) {
  try {
    return load();
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.rfind(fileOf(spec) + ":", 0) == 0) throw;
    if (!file.empty() && what.find(file) == std::string::npos) what = file + ": " + what;
    fail(spec, field, what);
  }
}

robot::PackagePath packagePath(const ProblemSpec& spec, const BuildOptions& options) {
  robot::PackagePath p;
  for (const auto& d : spec.robot.packagePath) p.add(d);
  for (const auto& d : options.packagePath) p.add(d);
  const auto env = robot::PackagePath::fromEnvironment();
  for (const auto& d : env.dirs) p.add(d);
  return p;
}

/// The robot of an OMPL.app .cfg: one rigid link with the robot mesh,
/// moved as OMPL.app moves it (RigidBodyGeometry's robot shift): the mean
/// of its vertices at the body origin (in the plane: x and y only).
robot::Model rigidMeshModel(const ProblemSpec& spec, std::vector<std::string>& notices) {
  robot::Model m;
  m.name = std::filesystem::path(spec.robotMesh).stem().string();
  m.sourcePath = spec.robotMesh;
  m.base = spec.is2d ? robot::BaseType::Planar : robot::BaseType::Floating;
  robot::Link link;
  link.name = "robot";
  robot::Geometry g;
  g.kind = robot::Geometry::Kind::Mesh;
  g.meshPath = spec.robotMesh;
  // The mesh is loaded as stored; its link frame turns COLLADA's up axis
  // (so that a viewer drawing the link sees what the checker sees).
  Eigen::Vector3d centre = collision::omplAppRobotCenter(spec.robotMesh);
  if (spec.is2d) centre.z() = 0.0;
  g.origin.linear() = collision::upAxisRotation(spec.robotMesh);
  g.origin.translation() = -centre;
  if (centre.norm() > 0.0) {
    std::ostringstream note;
    note << "robot mesh centred as OMPL.app centres it: its vertex mean (" << centre.x() << ", "
         << centre.y() << ", " << centre.z() << ") is the body origin";
    notices.push_back(note.str());
  }
  link.collision.push_back(g);
  link.visual.push_back(g);
  m.links.push_back(link);
  return m;
}

std::shared_ptr<const collision::World> buildWorld(const ProblemSpec& spec,
                                                   const robot::PackagePath& packages,
                                                   std::shared_ptr<collision::MeshCache> meshes) {
  collision::World::Builder builder(meshes);
  int index = 0;
  for (const auto& s : spec.world) {
    const std::string name = s.name.empty() ? "world[" + std::to_string(index) + "]" : s.name;
    robot::Geometry g;
    switch (s.kind) {
      case ShapeSpec::Kind::Box:
        g.kind = robot::Geometry::Kind::Box;
        break;
      case ShapeSpec::Kind::Sphere:
        g.kind = robot::Geometry::Kind::Sphere;
        break;
      case ShapeSpec::Kind::Cylinder:
        g.kind = robot::Geometry::Kind::Cylinder;
        break;
      case ShapeSpec::Kind::Mesh:
        g.kind = robot::Geometry::Kind::Mesh;
        break;
    }
    g.size = s.size;
    g.meshPath = s.meshPath;
    g.scale = s.scale;
    const std::string field = spec.fromCfg ? "world"
                                           : "world[" + std::to_string(index) + "]" +
                                                 (s.kind == ShapeSpec::Kind::Mesh ? ".mesh" : "");
    inField(spec, field, "", [&] { builder.add(name, g, s.pose.isometry()); });
    ++index;
  }
  if (!spec.worldUrdf.empty()) {
    const robot::Model w = inField(spec, "world_urdf", spec.worldUrdf, [&] {
      return robot::loadUrdf(spec.worldUrdf, packages, robot::BaseType::Fixed);
    });
    robot::Data data(w);
    std::vector<double> q(std::max<std::size_t>(1, w.dofCount()), 0.0);
    for (std::size_t d = 0; d < w.dofCount(); ++d) {
      const auto& j = w.joints[w.dofJoints[d]];
      q[d] = std::clamp(0.0, j.lower, j.upper);
    }
    robot::forwardKinematics(w, data, Eigen::Isometry3d::Identity(), q.data());
    for (std::size_t l = 0; l < w.links.size(); ++l) {
      int k = 0;
      for (const auto& g : w.links[l].collision) {
        inField(spec, "world_urdf", spec.worldUrdf, [&] {
          builder.add(w.links[l].name + (k > 0 ? "#" + std::to_string(k) : ""), g,
                      data.linkPose[l] * g.origin);
        });
        ++k;
      }
    }
  }
  return builder.build();
}

/// The model dofs of a level, in the order the level lists them.
std::vector<int> levelDofs(const ProblemSpec& spec, const LevelSpec& level, std::size_t k,
                           const robot::Model& model, const robot::Model* own) {
  const std::string field = "levels[" + std::to_string(k) + "]";
  try {
    switch (level.kind) {
      case LevelSpec::Kind::Sphere:
        return {};
      case LevelSpec::Kind::Full: {
        std::vector<int> all(model.dofCount());
        for (std::size_t d = 0; d < all.size(); ++d) all[d] = static_cast<int>(d);
        return all;
      }
      case LevelSpec::Kind::Subset:
        if (!level.joints.empty()) return robot::dofsOfJoints(model, level.joints);
        if (level.firstJoints == 0 && spec.robot.base == robot::BaseType::Fixed) {
          fail(spec, field + ".joints",
               "0 joints of a fixed-base robot leave nothing to plan; 'joints: 0' is the "
               "base alone of a floating or planar robot");
        }
        if (level.firstJoints < 0 || std::size_t(level.firstJoints) > model.dofCount()) {
          fail(spec, field + ".joints",
               "asks for " + std::to_string(level.firstJoints) + " joints, the robot has " +
                   std::to_string(model.dofCount()));
        }
        return robot::firstDofs(model, level.firstJoints);
      case LevelSpec::Kind::Urdf: {
        std::vector<std::string> names;
        for (int j : own->dofJoints) names.push_back(own->joints[j].name);
        return robot::dofsOfJoints(model, names);
      }
    }
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(fileOf(spec), 0) == 0) throw;
    fail(spec, field, e.what());
  }
  return {};
}

LevelLayout::Base baseOf(robot::BaseType base, bool sphere) {
  switch (base) {
    case robot::BaseType::Fixed:
      return LevelLayout::Base::Fixed;
    case robot::BaseType::Planar:
      return sphere ? LevelLayout::Base::R2 : LevelLayout::Base::SE2;
    case robot::BaseType::Floating:
      return sphere ? LevelLayout::Base::R3 : LevelLayout::Base::SE3;
  }
  return LevelLayout::Base::Fixed;
}

std::vector<double> restConfiguration(const robot::Model& model) {
  std::vector<double> q(model.dofCount());
  for (std::size_t d = 0; d < q.size(); ++d) {
    const auto& j = model.joints[model.dofJoints[d]];
    q[d] = std::clamp(0.0, j.lower, j.upper);
  }
  return q;
}

/// Base bounds: the file's, or the world's box and the start and goal,
/// grown by the robot's radius.
void baseBounds(const ProblemSpec& spec, const collision::World& world, double radius,
                Eigen::Vector3d& lower, Eigen::Vector3d& upper) {
  if (spec.robot.bounds) {
    lower = spec.robot.bounds->min;
    upper = spec.robot.bounds->max;
    if (spec.robot.base == robot::BaseType::Planar) {
      lower.z() = 0.0;
      upper.z() = 0.0;
    }
    return;
  }
  lower = spec.start.base.xyz.cwiseMin(spec.goal.base.xyz);
  upper = spec.start.base.xyz.cwiseMax(spec.goal.base.xyz);
  if (!world.empty()) {
    lower = lower.cwiseMin(world.bounds().lower);
    upper = upper.cwiseMax(world.bounds().upper);
  }
  const double pad = std::max(radius, 1e-3);
  lower.array() -= pad;
  upper.array() += pad;
  if (spec.robot.base == robot::BaseType::Planar) {
    lower.z() = 0.0;
    upper.z() = 0.0;
  }
}

std::string describeRobotLevel(const LevelSpec& level, const robot::Model& model,
                               const std::vector<int>& dofs) {
  std::ostringstream out;
  if (level.kind == LevelSpec::Kind::Full) return "the full robot";
  if (level.kind == LevelSpec::Kind::Urdf) return "its own URDF " + level.urdf;
  if (dofs.empty()) return "the base link alone";
  out << "joints";
  for (int d : dofs) out << ' ' << model.joints[model.dofJoints[d]].name;
  return out.str();
}

Level::Kind levelKind(LevelSpec::Kind kind, LevelLayout::Base base) {
  switch (kind) {
    case LevelSpec::Kind::Sphere:
      return base == LevelLayout::Base::R2 ? Level::Kind::Disk : Level::Kind::Sphere;
    case LevelSpec::Kind::Subset:
      return Level::Kind::Subset;
    case LevelSpec::Kind::Urdf:
      return Level::Kind::Urdf;
    case LevelSpec::Kind::Full:
      return Level::Kind::Full;
  }
  return Level::Kind::Full;
}

}  // namespace

Problem buildProblem(const ProblemSpec& spec, const BuildOptions& options) {
  Problem problem;
  problem.name = spec.name;
  problem.sourcePath = spec.sourcePath;
  problem.notices = spec.notices;
  problem.plannerName = spec.planner.name;
  problem.timeLimit = spec.planner.timeLimit;
  problem.seed = spec.planner.seed;
  problem.plannerParameters = spec.planner.parameters;

  const robot::PackagePath packages = packagePath(spec, options);
  const std::string robotField = spec.fromCfg ? "robot" : "robot.urdf";
  const std::string robotFile = spec.fromCfg ? spec.robotMesh : spec.robot.urdf;
  auto model = inField(spec, robotField, robotFile, [&] {
    return std::make_shared<const robot::Model>(
        spec.fromCfg ? rigidMeshModel(spec, problem.notices)
                     : robot::loadUrdf(spec.robot.urdf, packages, spec.robot.base));
  });
  for (const auto& w : model->warnings) problem.notices.push_back(w);
  // .cfg meshes are read as OMPL.app reads them (COLLADA's up axis
  // honoured: the world's by the loader, the robot's by its link frame);
  // meshes named by a URDF keep the ROS convention (mesh.h).
  auto meshes = std::make_shared<collision::MeshCache>();
  collision::ShapeFactory factory(meshes);
  auto geometry = inField(spec, robotField, robotFile, [&] {
    return std::make_shared<const collision::RobotGeometry>(*model, factory);
  });
  auto worldMeshes = meshes;
  if (spec.fromCfg) {
    worldMeshes = std::make_shared<collision::MeshCache>(
        collision::MeshLoadOptions{collision::MeshLoadOptions::UpAxis::Honour});
  }
  auto world = buildWorld(spec, packages, worldMeshes);

  collision::RobotCollisionChecker::LinkPairs disabled;
  if (!spec.robot.srdf.empty()) {
    const robot::Srdf srdf = inField(spec, "robot.srdf", spec.robot.srdf,
                                     [&] { return robot::loadSrdf(spec.robot.srdf, *model); });
    for (const auto& w : srdf.warnings) problem.notices.push_back(w);
    disabled = srdf.disabledCollisions;
  }

  std::vector<LevelSpec> levels = spec.levels;
  if (spec.autoLevels) {
    levels = detail::automaticLevels(*model, *geometry, problem.notices);
  }
  if (levels.empty() || levels.back().kind != LevelSpec::Kind::Full) {
    levels.push_back(LevelSpec{});  // Kind::Full
  }
  const double delta = options.delta.value_or(1.2);
  problem.delta = delta;

  // The coordinate order: level by level (see build.h).
  std::vector<std::shared_ptr<const robot::Model>> ownModels(levels.size());
  std::vector<std::vector<int>> dofsPerLevel(levels.size());
  std::vector<int> order;
  std::vector<bool> used(model->dofCount(), false);
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const LevelSpec& level = levels[k];
    if (level.kind == LevelSpec::Kind::Sphere && k != 0) {
      fail(spec, "levels[" + std::to_string(k) + "]",
           "a sphere or disk level must be the first (coarsest) level");
    }
    if (level.kind == LevelSpec::Kind::Urdf) {
      robot::BaseType base = robot::BaseType::Fixed;
      for (const auto& f : level.spaceFactors) {
        if (f.kind == SpaceFactor::Kind::SE3) base = robot::BaseType::Floating;
        if (f.kind == SpaceFactor::Kind::SE2) base = robot::BaseType::Planar;
      }
      ownModels[k] = inField(spec, "levels[" + std::to_string(k) + "].urdf", level.urdf, [&] {
        return std::make_shared<const robot::Model>(robot::loadUrdf(level.urdf, packages, base));
      });
    }
    dofsPerLevel[k] = levelDofs(spec, level, k, *model, ownModels[k].get());
    if (k > 0) {
      const std::set<int> mine(dofsPerLevel[k].begin(), dofsPerLevel[k].end());
      for (int d : dofsPerLevel[k - 1]) {
        if (!mine.count(d)) {
          fail(spec, "levels",
               "levels " + std::to_string(k) + " and " + std::to_string(k + 1) +
                   " do not nest: joint '" + model->joints[model->dofJoints[d]].name +
                   "' of level " + std::to_string(k) + " is missing from level " +
                   std::to_string(k + 1));
        }
      }
    }
    for (int d : dofsPerLevel[k]) {
      if (!used[d]) {
        used[d] = true;
        order.push_back(d);
      }
    }
  }

  // The nested robots.
  const std::vector<double> rest = restConfiguration(*model);
  std::vector<LevelRobot> robots(levels.size());
  double robotRadius = 0.0;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const LevelSpec& level = levels[k];
    LevelRobot& r = robots[k];
    r.world = world;
    const bool sphere = level.kind == LevelSpec::Kind::Sphere;
    r.layout.base = baseOf(spec.robot.base, sphere);
    if (level.kind == LevelSpec::Kind::Urdf && level.spaceFactors.size() == 1 &&
        level.spaceFactors[0].kind == SpaceFactor::Kind::R &&
        spec.robot.base != robot::BaseType::Fixed) {
      r.layout.base = spec.robot.base == robot::BaseType::Floating ? LevelLayout::Base::R3
                                                                   : LevelLayout::Base::R2;
    }
    const std::string field = "levels[" + std::to_string(k) + "]";
    if (sphere) {
      const std::string& root = model->links[0].name;
      if (!level.link.empty() && level.link != root) {
        const std::string linkField = field + (level.disk ? ".disk.link" : ".sphere.link");
        if (model->linkIndex(level.link) < 0)
          fail(spec, linkField, "unknown link '" + level.link + "'");
        fail(spec, linkField,
             "the sphere must be centred at the base origin, on the root link '" + root +
                 "' (the quotient map keeps only the base position)");
      }
      // The sphere is centred at a point of the root link (its offset); the
      // level's state is that point's position (spaces::BodyPointSpace).
      const double inscribed = detail::inscribedRadius(*model, *geometry, level.offset);
      double radius = level.radius.value_or(inscribed);
      if (radius <= 0.0) {
        fail(spec, field,
             "the root link's geometry does not contain the sphere's centre, so no sphere "
             "fits; give sphere.radius");
      }
      if (spec.robot.base == robot::BaseType::Planar && level.offset.z() != 0.0) {
        fail(spec, field + ".disk.offset",
             "a disk's centre must have z = 0: the disk moves in the plane of the base");
      }
      r.layout.bodyPoint = level.offset;
      const double d = level.delta.value_or(delta);
      r.sphereRadius = radius * d;
      r.thinnest = 2.0 * r.sphereRadius;
      std::ostringstream desc;
      desc << "sphere r=" << r.sphereRadius << " m (" << radius << " m x delta " << d << ") at ";
      if (level.offset.isZero(0.0)) {
        desc << "the origin";
      } else {
        desc << "(" << level.offset.x() << ", " << level.offset.y() << ", " << level.offset.z()
             << ")";
      }
      desc << " of link '" << model->links[0].name << "'";
      r.description = desc.str();
      continue;
    }
    const robot::Model& m = ownModels[k] ? *ownModels[k] : *model;
    r.layout.modelDofs = m.dofCount();
    r.layout.rest = ownModels[k] ? restConfiguration(m) : rest;
    const std::size_t count = dofsPerLevel[k].size();
    for (std::size_t i = 0; i < count; ++i) {
      const int d = order[i];
      if (ownModels[k]) {
        const int j = m.jointIndex(model->joints[model->dofJoints[d]].name);
        r.layout.dofs.push_back(m.joints[j].dof);
      } else {
        r.layout.dofs.push_back(d);
      }
    }
    if (r.layout.base == LevelLayout::Base::Fixed && count == 0) {
      fail(spec, field, "a level of a fixed-base robot needs at least one joint");
    }
    std::vector<int> modelDofs(r.layout.dofs.begin(), r.layout.dofs.end());
    const std::vector<bool> active = robot::linksDependingOnlyOn(m, modelDofs);
    if (ownModels[k]) {
      auto ownGeometry = inField(spec, field + ".urdf", level.urdf, [&] {
        return std::make_shared<const collision::RobotGeometry>(m, factory);
      });
      r.checker = std::make_shared<collision::RobotCollisionChecker>(ownModels[k], ownGeometry,
                                                                     world, active, disabled, true);
    } else {
      r.checker = std::make_shared<collision::RobotCollisionChecker>(model, geometry, world, active,
                                                                     disabled, true);
    }
    r.reach = collision::computeReach(m, r.checker->geometry(), active);
    r.thinnest = collision::thinnestPart(r.checker->geometry(), active);
    r.description = describeRobotLevel(level, *model, dofsPerLevel[k]);
    robotRadius = std::max(robotRadius, r.reach.baseRadius);
  }

  Eigen::Vector3d lower, upper;
  baseBounds(spec, *world, robotRadius, lower, upper);
  detail::checkBaseBounds(spec, lower, upper);
  detail::noteWorldOutsideBounds(
      *world, lower, upper, spec.robot.base == robot::BaseType::Planar ? 2 : 3, problem.notices);

  // Spaces, checkers and motion validators.
  const double worldThinnest = world->thinnestPart();
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const robot::Model& m = ownModels[k] ? *ownModels[k] : *model;
    auto space = detail::makeLevelSpace(robots[k].layout, m, lower, upper);
    if (levels[k].kind == LevelSpec::Kind::Urdf) {
      int declared = 0;
      for (const auto& f : levels[k].spaceFactors) declared += f.dimension;
      if (declared != static_cast<int>(space->getDimension())) {
        fail(spec, "levels[" + std::to_string(k) + "].space",
             "declares " + levels[k].space + " (dimension " + std::to_string(declared) +
                 "), but the level's robot moves in " + spaces::describeSpace(*space) +
                 " (dimension " + std::to_string(space->getDimension()) + ")");
      }
    }
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const double resolution = spec.planner.motionResolution.value_or(
        std::max(kMinResolution, std::min(robots[k].thinnest, worldThinnest)));
    Level level;
    level.name = levels[k].name.empty() ? "level" + std::to_string(k + 1) : levels[k].name;
    detail::checkMotionLimits(spec, k, level.name, robots[k], m, lower, upper, resolution);
    detail::wireLevel(si, robots[k], resolution);
    level.si = si;
    level.description = robots[k].description;
    level.resolution = resolution;
    level.kind = levelKind(levels[k].kind, robots[k].layout.base);
    problem.levels.push_back(level);
  }
  // Consecutive levels must be quotients: the error names both levels.
  for (std::size_t k = 1; k < problem.levels.size(); ++k) {
    try {
      spaces::QuotientSpace q(problem.levels[k].si->getStateSpace(),
                              problem.levels[k - 1].si->getStateSpace());
    } catch (const InputError& e) {
      fail(spec, "levels",
           "level " + std::to_string(k) + " (" + problem.levels[k - 1].name +
               ") is not a quotient of level " + std::to_string(k + 1) + " (" +
               problem.levels[k].name + "): " + e.what());
    }
  }

  // Start and goal.
  const LevelRobot& full = robots.back();
  const auto& fullSi = problem.full();
  auto toReals = [&](const StateSpec& st, const std::string& which) {
    std::vector<double> v;
    if (spec.robot.base == robot::BaseType::Floating) {
      const auto& p = st.base.xyz;
      const auto& r = st.base.rotation;
      v = {p.x(), p.y(), p.z(), r.x(), r.y(), r.z(), r.w()};
    } else if (spec.robot.base == robot::BaseType::Planar) {
      const Eigen::Vector3d x = st.base.rotation * Eigen::Vector3d::UnitX();
      v = {st.base.xyz.x(), st.base.xyz.y(), std::atan2(x.y(), x.x())};
    }
    for (const auto& [name, value] : st.joints) {
      const int j = model->jointIndex(name);
      if (j < 0) fail(spec, which + ".joints", "unknown joint '" + name + "'");
      if (model->joints[j].dof < 0) {
        fail(spec, which + ".joints", "joint '" + name + "' is fixed or a mimic joint, not a dof");
      }
      const auto& joint = model->joints[j];
      if (value < joint.lower - 1e-9 || value > joint.upper + 1e-9) {
        std::ostringstream msg;
        msg << "joint '" << name << "' = " << value << " is outside its limits [" << joint.lower
            << ", " << joint.upper << "]";
        fail(spec, which + ".joints", msg.str());
      }
    }
    for (int d : order) {
      const auto& joint = model->joints[model->dofJoints[d]];
      auto it = st.joints.find(joint.name);
      v.push_back(it != st.joints.end() ? it->second : rest[d]);
    }
    if (spec.robot.base != robot::BaseType::Fixed) {
      const int axes = spec.robot.base == robot::BaseType::Planar ? 2 : 3;
      for (int i = 0; i < axes; ++i) {
        const double x = st.base.xyz[i];
        if (x < lower[i] - 1e-9 || x > upper[i] + 1e-9) {
          std::ostringstream msg;
          msg << "xyz"[i] << " = " << x << " is outside the base bounds [" << lower[i] << ", "
              << upper[i] << "] (robot.bounds)";
          fail(spec, which + ".base", msg.str());
        }
      }
    }
    ob::ScopedState<> s(fullSi->getStateSpace());
    s = v;
    if (const std::string why = stateProblem(*fullSi, s.get()); !why.empty()) {
      fail(spec, which, why);
    }
    return v;
  };
  problem.start = toReals(spec.start, "start");
  problem.goal = toReals(spec.goal, "goal");
  (void)full;

  // Coordinate names.
  if (spec.robot.base == robot::BaseType::Floating) {
    problem.coordinateNames = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  } else if (spec.robot.base == robot::BaseType::Planar) {
    problem.coordinateNames = {"x", "y", "theta"};
  }
  for (int d : order) problem.coordinateNames.push_back(model->joints[model->dofJoints[d]].name);

  problem.epsilon = spec.robot.base == robot::BaseType::Fixed ? 0.1 : 0.01;

  // Certification on a checker of its own, at a step from the geometry.
  auto fine = std::make_shared<ob::SpaceInformation>(fullSi->getStateSpace());
  const double certRes = detail::certificationStep(*world, robots.back(), problem.notices);
  detail::wireLevel(fine, robots.back(), certRes);
  problem.certify = makeCertifier(fine);
  problem.certificateSi = fine;

  auto scene = std::make_shared<Scene>();
  scene->model = model;
  scene->world = world;
  scene->linkPoses = [model, layout = robots.back().layout, space = fullSi->getStateSpace()](
                         const std::vector<double>& reals, std::vector<Eigen::Isometry3d>& poses) {
    ob::ScopedState<> s(space);
    s = reals;
    Eigen::Isometry3d base;
    std::vector<double> q(std::max<std::size_t>(1, layout.modelDofs));
    detail::toConfiguration(layout, s.get(), base, q.data());
    robot::Data data(*model);
    robot::forwardKinematics(*model, data, base, q.data());
    poses = data.linkPose;
  };
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const std::size_t count = dofsPerLevel[k].size();
    scene->levelLink.push_back(
        count == 0 ? 0 : model->joints[model->dofJoints[order[count - 1]]].childLink);
  }
  problem.scene = scene;

  if (options.nestingSamples > 0) {
    detail::checkNesting(problem, robots, options.nestingSamples);
  }
  return problem;
}

Problem loadProblemFile(const std::string& path, const BuildOptions& options) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (!std::filesystem::exists(path)) throw InputError(path + ": file not found");
  if (ext == ".yaml" || ext == ".yml") return buildProblem(loadProblemYaml(path), options);
  if (ext == ".cfg") return buildProblem(loadProblemCfg(path), options);
  throw InputError(path + ": unknown problem file type '" + ext +
                   "' (expected .yaml, .yml or an OMPL.app .cfg)");
}

}  // namespace qmp::problem
