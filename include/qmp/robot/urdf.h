/// @file
/// @brief Builds a robot::Model from a URDF file (parsed by urdfdom).
///
/// What the loader guarantees:
/// - links are ordered parent first, by a depth-first walk from the root
///   that visits children in the order their joints appear in the file;
///   joints[i] is the parent joint of links[i + 1], and dofs are numbered in
///   the same walk (the "URDF dof order"); mimic joints get no dof;
/// - revolute and prismatic limits come from <limit>, continuous joints get
///   [-pi, pi]; axes are normalised;
/// - collision and visual geometry keep their origin and mesh scale; mesh
///   references are resolved by PackagePath::resolve relative to the URDF's
///   folder. A collision mesh that cannot be found is an InputError; a
///   visual mesh that cannot be found is dropped with an entry in
///   Model::warnings, because planning never needs it.
///
/// Floating and planar joints inside the URDF are rejected: the problem file
/// gives the base (BaseType), and the base is not part of q.
#pragma once

#include <string>

#include "qmp/robot/model.h"
#include "qmp/robot/package_path.h"

namespace qmp::robot {

/// Loads `path`. @throws qmp::InputError naming the file (and the element,
/// where known) for a missing file, malformed XML, or an unsupported URDF.
Model loadUrdf(const std::string& path, const PackagePath& packages,
               BaseType base = BaseType::Fixed);

/// Builds a model from URDF text. Relative mesh paths are taken relative to
/// `sourceDir`; `sourceName` is the name that error messages use.
Model parseUrdfString(const std::string& xml, const std::string& sourceDir,
                      const PackagePath& packages, BaseType base = BaseType::Fixed,
                      const std::string& sourceName = "<URDF string>");

}  // namespace qmp::robot
