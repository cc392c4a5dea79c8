// Numbers and notices the builder takes from the geometry: the
// certificate's step, and whether the world lies where the robot may go.
// Private to problem/.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "level_robot.h"
#include "qmp/collision/world.h"

namespace qmp::problem::detail {

/// The certificate's step (metres of the largest robot-point displacement,
/// or of the world's unit; docs/problem-format.md): at most the thinnest
/// part of the robot and of the world, and at most 2 mm in a world in
/// metres; in a world with a side over 100 units, at most the same fraction
/// of the robot's size (2 mm per metre of its diameter about the base
/// origin), with a notice. Never below a tenth of that cap.
double certificationStep(const collision::World& world, const LevelRobot& robot,
                         std::vector<std::string>& notices);

/// A notice if the world's box misses the base bounds [lower, upper] on
/// the first `axes` axes (a sign of the wrong units or up axis).
void noteWorldOutsideBounds(const collision::World& world, const Eigen::Vector3d& lower,
                            const Eigen::Vector3d& upper, int axes,
                            std::vector<std::string>& notices);

}  // namespace qmp::problem::detail
