#include "auto_levels.h"

#include <algorithm>
#include <functional>
#include <set>
#include <sstream>

#include <ompl/util/RandomNumbers.h>

#include "auto_levels_solid.h"
#include "qmp/collision/robot_checker.h"
#include "qmp/spaces/owned_state.h"
#include "qmp/spaces/quotient_space.h"
#include "qmp/spaces/sampling.h"
#include "shape_depth.h"

namespace qmp::problem::detail {
namespace {

/// Dofs (mimic joints count as their master) of the joint into `link` and
/// everything below it.
void subtreeDofs(const robot::Model& model, int link, std::set<int>& out) {
  const int pj = model.links[link].parentJoint;
  if (pj >= 0) {
    const auto& j = model.joints[pj];
    if (j.dof >= 0) out.insert(j.dof);
    if (j.mimicOf >= 0) out.insert(model.joints[j.mimicOf].dof);
  }
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    if (model.joints[j].parentLink == link) subtreeDofs(model, model.joints[j].childLink, out);
  }
}

std::vector<std::string> names(const robot::Model& model, const std::vector<int>& dofs,
                               std::size_t count) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count && i < dofs.size(); ++i) {
    out.push_back(model.joints[model.dofJoints[dofs[i]]].name);
  }
  return out;
}

LevelSpec subset(std::vector<std::string> joints, const std::string& name) {
  LevelSpec l;
  l.kind = LevelSpec::Kind::Subset;
  l.joints = std::move(joints);
  l.name = name;
  return l;
}

/// The arms of a fixed-base tree: the dof sets of the subtrees at the
/// first link where two or more subtrees with at least three dofs each
/// branch off. Empty for a chain.
std::vector<std::vector<int>> arms(const robot::Model& model) {
  int link = 0;
  for (;;) {
    std::vector<std::vector<int>> branches;
    int only = -1, withDofs = 0;
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      if (model.joints[j].parentLink != link) continue;
      std::set<int> dofs;
      subtreeDofs(model, model.joints[j].childLink, dofs);
      if (dofs.empty()) continue;
      ++withDofs;
      only = model.joints[j].childLink;
      if (dofs.size() >= 3) branches.emplace_back(dofs.begin(), dofs.end());
    }
    if (branches.size() >= 2) {
      std::stable_sort(branches.begin(), branches.end(),
                       [](const auto& a, const auto& b) { return a.size() > b.size(); });
      return branches;
    }
    if (withDofs != 1) return {};
    link = only;
  }
}

}  // namespace

double inscribedRadius(const robot::Model& model, const collision::RobotGeometry& geometry,
                       const Eigen::Vector3d& point) {
  const std::vector<int> body = collision::rigidBodies(model);
  robot::Data data(model);
  std::vector<double> q(std::max<std::size_t>(1, model.dofCount()), 0.0);
  robot::forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q.data());
  double best = 0.0;
  for (const auto& s : geometry.shapes()) {
    if (body[s.link] != body[0]) continue;
    const Eigen::Isometry3d pose = data.linkPose[s.link] * s.origin;
    best = std::max(best, depthInShape(s.shape, pose.inverse() * point));
  }
  return best;
}

/// The largest extent of the root body's shapes' boxes, in the body frame.
double bodySize(const robot::Model& model, const collision::RobotGeometry& geometry) {
  const std::vector<int> body = collision::rigidBodies(model);
  robot::Data data(model);
  std::vector<double> q(std::max<std::size_t>(1, model.dofCount()), 0.0);
  robot::forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q.data());
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(1e300), upper = -lower;
  for (const auto& s : geometry.shapes()) {
    if (body[s.link] != body[0]) continue;
    const Eigen::Isometry3d pose = data.linkPose[s.link] * s.origin;
    const Eigen::Vector3d h = s.shape.localHalfExtent;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(),
                                   (c & 4) ? h.z() : -h.z());
      const Eigen::Vector3d p = pose * (s.shape.localCenter + corner);
      lower = lower.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
  }
  return upper.x() >= lower.x() ? (upper - lower).maxCoeff() : 0.0;
}

BodySphere largestBodySphere(const robot::Model& model, const collision::RobotGeometry& geometry,
                             bool planar) {
  using Kind = robot::Geometry::Kind;
  const std::vector<int> body = collision::rigidBodies(model);
  robot::Data data(model);
  std::vector<double> q(std::max<std::size_t>(1, model.dofCount()), 0.0);
  robot::forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q.data());
  BodySphere out;
  std::ostringstream notes;
  int shapes = 0;
  for (const auto& s : geometry.shapes()) {
    if (body[s.link] != body[0]) continue;
    ++shapes;
    const Eigen::Isometry3d pose = data.linkPose[s.link] * s.origin;
    // Each shape's own best centre, in its frame.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0.0;
    if (s.shape.kind == Kind::Mesh && s.shape.mesh) {
      const SolidMesh solid = makeSolid(*s.shape.mesh);
      // In the plane the centre must be at z = 0 of the body: searched in
      // the shape's frame only when that frame keeps z (no tilt).
      const bool planarSearch =
          planar && (pose.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-9;
      if (planar && !planarSearch) continue;
      InscribedSphere found;
      if (planarSearch) {
        // The body's plane z = 0 is z = -tz in the shape's frame: shift it to 0.
        const double tz = pose.translation().z();
        SolidMesh shifted = solid;
        for (auto& v : shifted.vertices) v.z() += tz;
        shifted.lower.z() += tz;
        shifted.upper.z() += tz;
        found = largestInscribedSphere(shifted, true);
        found.centre.z() -= tz;
      } else {
        found = largestInscribedSphere(solid, false);
      }
      notes << (shapes > 1 ? "; " : "") << found.note;
      if (!found.found) continue;
      centre = found.centre;
      radius = found.radius;
      out.candidates += found.candidates;
    } else {
      centre.setZero();  // boxes, spheres and cylinders are deepest at their centre
      radius = depthInShape(s.shape, centre);
      if (planar && std::abs(pose.translation().z()) > 1e-12) continue;
      out.candidates += 1;
    }
    const Eigen::Vector3d inBody = pose * centre;
    if (radius > out.radius) {
      out.radius = radius;
      out.centre = planar ? Eigen::Vector3d(inBody.x(), inBody.y(), 0.0) : inBody;
    }
  }
  out.note = notes.str();
  return out;
}

namespace {

/// The sphere (disk) level of a floating (planar) base: the largest sphere
/// found inside the root link's body; its centre at the base origin if a
/// sphere there is nearly as large (the plain quotient map, no body point).
LevelSpec bodySphereLevel(const robot::Model& model, const collision::RobotGeometry& geometry,
                          bool planar, std::vector<std::string>& notices) {
  constexpr double kPreferOrigin = 0.95;
  LevelSpec s;
  s.kind = LevelSpec::Kind::Sphere;
  s.disk = planar;
  s.name = planar ? "disk" : "sphere";
  const char* what = planar ? "disk" : "sphere";
  const double atOrigin = inscribedRadius(model, geometry, Eigen::Vector3d::Zero());
  const BodySphere best = largestBodySphere(model, geometry, planar);
  std::ostringstream msg;
  msg << "levels: auto: " << what << " candidates: ";
  if (!best.note.empty()) msg << best.note << "; ";
  if (best.radius <= 0.0 && atOrigin <= 0.0) {
    msg << "no " << what << " fits inside the body: no " << (planar ? "R2" : "R3") << " level";
    notices.push_back(msg.str());
    return s;
  }
  msg << "at the base origin r = " << atOrigin << " m; best r = " << best.radius << " m at ("
      << best.centre.x() << ", " << best.centre.y() << ", " << best.centre.z() << ")";
  if (atOrigin >= kPreferOrigin * best.radius) {
    s.radius = atOrigin;
    if (atOrigin >= best.radius) {
      msg << ": kept the origin (no larger sphere found)";
    } else {
      msg << ": kept the origin (within " << (1.0 - kPreferOrigin) * 100 << "% of the best)";
    }
  } else {
    s.radius = best.radius;
    s.offset = best.centre;
    msg << ": kept the best (its quotient map projects that body point)";
  }
  const double size = bodySize(model, geometry);
  if (size > 0.0 && *s.radius < 0.05 * size) {
    msg << "; small against the body (r / size " << *s.radius / size << ")";
  }
  notices.push_back(msg.str());
  return s;
}

}  // namespace

std::vector<LevelSpec> automaticLevels(const robot::Model& model,
                                       const collision::RobotGeometry& geometry,
                                       std::vector<std::string>& notices) {
  std::vector<LevelSpec> levels;
  std::vector<int> all(model.dofCount());
  for (std::size_t d = 0; d < all.size(); ++d) all[d] = static_cast<int>(d);
  std::ostringstream note;
  note << "levels: auto: ";
  if (model.base != robot::BaseType::Fixed) {
    const bool planar = model.base == robot::BaseType::Planar;
    const LevelSpec sphere = bodySphereLevel(model, geometry, planar, notices);
    if (sphere.radius) {
      levels.push_back(sphere);
      note << (planar ? "R2 (disk" : "R3 (sphere") << " inscribed in the body)";
    }
    if (model.dofCount() > 0) {
      levels.push_back(subset({}, "base link"));
      note << (levels.size() > 1 ? " < " : "") << (planar ? "SE2" : "SE3")
           << " (the root link alone)";
    }
    note << " < the full robot";
  } else {
    const auto branches = arms(model);
    if (branches.size() >= 2) {
      const auto& a = branches[0];
      const auto& b = branches[1];
      std::vector<std::string> first = names(model, a, a.size());
      std::vector<std::string> second = names(model, b, b.size());
      auto cut = [](std::size_t n) { return n > 2 ? n - 2 : n; };
      levels.push_back(subset(names(model, a, cut(a.size())), "arm 1 prefix"));
      levels.push_back(subset(first, "arm 1"));
      std::vector<std::string> both = first;
      const auto bp = names(model, b, cut(b.size()));
      both.insert(both.end(), bp.begin(), bp.end());
      levels.push_back(subset(both, "arm 1 + arm 2 prefix"));
      both = first;
      both.insert(both.end(), second.begin(), second.end());
      if (both.size() < model.dofCount()) levels.push_back(subset(both, "both arms"));
      note << "a tree with two arms: R" << cut(a.size()) << " < R" << a.size() << " < R"
           << a.size() + cut(b.size()) << " < R" << a.size() + b.size();
      if (both.size() < model.dofCount()) note << " < R" << model.dofCount();
    } else if (model.dofCount() > 3) {
      levels.push_back(subset(names(model, all, model.dofCount() - 2), "first joints"));
      note << "a chain: R" << model.dofCount() - 2 << " < R" << model.dofCount();
    } else {
      note << "R" << model.dofCount() << " alone (too few joints to nest)";
    }
  }
  levels.push_back(LevelSpec{});
  levels.back().name = "full";
  notices.push_back(note.str());
  return levels;
}

namespace {

/// A point of the nested robot's geometry, in the world, with its link.
struct Sample {
  Eigen::Vector3d point;
  int link;
};

void pointsOfShape(const collision::Shape& shape, const Eigen::Isometry3d& pose, int link,
                   ompl::RNG& rng, std::vector<Sample>& out) {
  using Kind = robot::Geometry::Kind;
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    switch (shape.kind) {
      case Kind::Box:
        for (int a = 0; a < 3; ++a) p[a] = rng.uniformReal(-0.5, 0.5) * shape.size[a];
        break;
      case Kind::Sphere: {
        std::vector<double> v(3);
        rng.uniformInBall(shape.size[0], v);
        p = Eigen::Vector3d(v[0], v[1], v[2]);
        break;
      }
      case Kind::Cylinder: {
        std::vector<double> v(2);
        rng.uniformInBall(shape.size[0], v);
        p = Eigen::Vector3d(v[0], v[1], rng.uniformReal(-0.5, 0.5) * shape.size[1]);
        break;
      }
      case Kind::Mesh:
        if (!shape.mesh || shape.mesh->vertices.empty()) return;
        p = shape.mesh->vertices[rng.uniformInt(0, int(shape.mesh->vertices.size()) - 1)];
        break;
    }
    out.push_back({pose * p, link});
  }
}

/// The number of random configurations the nesting check tries: `samples`,
/// fewer for a level with large meshes, so that each point's inside test
/// (a pass over every triangle) stays within a fixed budget.
unsigned nestingConfigurations(const LevelRobot& outer, unsigned samples) {
  constexpr double kTriangleTests = 4e7;  // points x triangles, over all configurations
  constexpr unsigned kFewest = 20;
  std::size_t triangles = 0;
  for (const auto& s : outer.checker->geometry().shapes()) {
    if (s.shape.mesh) triangles += s.shape.mesh->triangles.size();
  }
  const double perConfiguration = 8.0 * static_cast<double>(std::max<std::size_t>(1, triangles));
  const double fit = kTriangleTests / perConfiguration;
  return fit >= samples ? samples : std::max(kFewest, static_cast<unsigned>(fit));
}

}  // namespace

void checkNesting(Problem& problem, const std::vector<LevelRobot>& robots, unsigned samples) {
  ompl::RNG rng(12345);
  for (std::size_t k = 1; k < robots.size(); ++k) {
    const LevelRobot& nested = robots[k - 1];
    const LevelRobot& outer = robots[k];
    if (!outer.checker) continue;
    const bool sameModel = nested.checker && &nested.checker->model() == &outer.checker->model();
    if (sameModel) {  // the same links at the same poses: nested by construction
      problem.levels[k - 1].nesting = "nesting: level " + std::to_string(k) +
                                      " is part of the robot of level " + std::to_string(k + 1) +
                                      " (the same links at the same poses): nested by construction";
      continue;
    }
    const auto& bundle = problem.levels[k].si->getStateSpace();
    const auto& base = problem.levels[k - 1].si->getStateSpace();
    spaces::QuotientSpace quotient(bundle, base);
    spaces::OwnedState q(bundle), p(base);
    const robot::Model& om = outer.checker->model();
    robot::Data od(om);
    std::vector<double> oq(std::max<std::size_t>(1, outer.layout.modelDofs));
    std::unique_ptr<robot::Data> nd;
    std::vector<double> nq(std::max<std::size_t>(1, nested.layout.modelDofs));
    if (nested.checker) nd = std::make_unique<robot::Data>(nested.checker->model());
    double worst = 0.0;
    std::string worstLink;
    std::vector<Sample> points;
    const unsigned configurations = nestingConfigurations(outer, samples);
    for (unsigned i = 0; i < configurations; ++i) {
      spaces::sampleUniform(*bundle, rng, q.get());
      quotient.project(q.get(), p.get());
      Eigen::Isometry3d ob, nb;
      toConfiguration(outer.layout, q.get(), ob, oq.data());
      toConfiguration(nested.layout, p.get(), nb, nq.data());
      robot::forwardKinematics(om, od, ob, oq.data());
      points.clear();
      if (nested.isSphere()) {
        pointsOfShape(collision::makeSphere(nested.sphereRadius), nb, -1, rng, points);
      } else {
        const auto& nm = nested.checker->model();
        robot::forwardKinematics(nm, *nd, nb, nq.data());
        for (const auto& s : nested.checker->geometry().shapes()) {
          if (!nested.checker->activeLinks().empty() && !nested.checker->activeLinks()[s.link])
            continue;
          pointsOfShape(s.shape, nd->linkPose[s.link] * s.origin, s.link, rng, points);
        }
      }
      for (const auto& sample : points) {
        double depth = -1e300;
        for (const auto& s : outer.checker->geometry().shapes()) {
          if (!outer.checker->activeLinks().empty() && !outer.checker->activeLinks()[s.link])
            continue;
          const Eigen::Isometry3d pose = od.linkPose[s.link] * s.origin;
          depth = std::max(depth, depthInShape(s.shape, pose.inverse() * sample.point));
          if (depth >= 0) break;
        }
        if (-depth > worst) {
          worst = -depth;
          worstLink = sample.link < 0
                          ? "the sphere"
                          : "link '" + nested.checker->model().links[sample.link].name + "'";
        }
      }
    }
    std::ostringstream msg;
    if (worst > 1e-9) {
      msg << "nesting: level " << k << " is not inside level " << k + 1 << ": " << worstLink
          << " sticks out by up to " << worst << " m";
      if (nested.isSphere()) msg << " (delta inflates the sphere on purpose, heuristic c)";
    } else {
      msg << "nesting: level " << k << " lies inside level " << k + 1 << " (" << configurations
          << " random configurations)";
    }
    problem.levels[k - 1].nesting = msg.str();
    problem.notices.push_back(msg.str());
  }
}

}  // namespace qmp::problem::detail
