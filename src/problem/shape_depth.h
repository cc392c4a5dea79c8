// Point-in-shape depth for the nesting check and the inscribed sphere of
// automatic levels. Private to problem/.
#pragma once

#include <Eigen/Geometry>

#include "qmp/collision/geometry.h"

namespace qmp::problem::detail {

/// Signed depth of a point (in the shape's frame) in a shape: > 0 inside
/// (distance to the boundary), < 0 outside (minus the distance to it).
/// Meshes use the generalized winding number of the cleaned mesh
/// (auto_levels_solid.h) and the distance to its triangles.
double depthInShape(const collision::Shape& shape, const Eigen::Vector3d& p);

}  // namespace qmp::problem::detail
