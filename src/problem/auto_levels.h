// Automatic levels (the paper's first piece of future work) and the
// nesting check. Private to problem/.
#pragma once

#include <string>
#include <vector>

#include "level_robot.h"
#include "qmp/collision/robot_geometry.h"
#include "qmp/problem/problem.h"
#include "qmp/problem/spec.h"

namespace qmp::problem::detail {

/// The levels qmp chooses for a robot, coarse to fine (the last is Full):
/// - a floating (planar) rigid body: the largest sphere (disk) found inside
///   it (at its origin if one there is nearly as large), then the body;
/// - a floating articulated robot: the sphere, the root link alone, then
///   the full robot;
/// - a fixed-base chain of n joints: its first n-2 joints, then all;
/// - a fixed-base tree with two or more arms: the first arm's prefix, that
///   arm, plus the second arm's prefix, plus the second arm, then all.
/// The choice is appended to `notices`.
std::vector<LevelSpec> automaticLevels(const robot::Model& model,
                                       const collision::RobotGeometry& geometry,
                                       std::vector<std::string>& notices);

/// The radius of the largest sphere centred at `point` (root-link frame)
/// that lies inside one of the shapes of the root link's rigid body; 0 if
/// the point is in none.
double inscribedRadius(const robot::Model& model, const collision::RobotGeometry& geometry,
                       const Eigen::Vector3d& point);

/// The largest sphere found inside one shape of the root link's rigid body
/// (meshes: auto_levels_solid.h; primitives at their centre). `planar`: its
/// centre in the plane z = 0 of the body. radius 0: none found.
struct BodySphere {
  Eigen::Vector3d centre{Eigen::Vector3d::Zero()};  ///< root-link frame
  double radius{0.0};
  std::size_t candidates{0};
  std::string note;  ///< the mesh search's account
};
BodySphere largestBodySphere(const robot::Model& model, const collision::RobotGeometry& geometry,
                             bool planar);

/// The largest side of the root body's bounding box (its size).
double bodySize(const robot::Model& model, const collision::RobotGeometry& geometry);

/// The nesting condition V_k(p) within V_{k+1}(p o q), sampled: random
/// configurations of each level, points on the nested robot's geometry,
/// each tested inside the next level's geometry. A violation is a notice
/// naming the worst link and how far it sticks out.
void checkNesting(Problem& problem, const std::vector<LevelRobot>& robots, unsigned samples);

}  // namespace qmp::problem::detail
