/// @file
/// @brief The search path for `package://NAME/...` URIs in URDF files.
///
/// ROS finds a package by crawling ROS_PACKAGE_PATH for package.xml files.
/// Without ROS installed, qmp does a shallow version of that: for each folder
/// D of the path, in order, the root of package NAME is
///   1. D/NAME, if that folder exists;
///   2. D itself, if D's basename is NAME or D/package.xml has <name>NAME</name>;
///   3. any immediate sub-folder S of D whose S/package.xml has <name>NAME</name>.
/// Deeper folders are not searched. Among the roots found, the first one that
/// holds the requested file wins; if none holds it, the first root is used
/// (so that the caller can report the missing file).
#pragma once

#include <string>
#include <vector>

namespace qmp::robot {

struct PackagePath {
  std::vector<std::string> dirs;  ///< searched in order

  /// The folders of ROS_PACKAGE_PATH (':'-separated, empty entries skipped);
  /// empty if the variable is unset.
  static PackagePath fromEnvironment();

  /// Appends one folder (ignored if empty).
  void add(const std::string& dir);
  /// Appends the folders of a ':'-separated list.
  void addList(const std::string& colonSeparated);

  /// Every root of package `name`, in search order (see the file comment).
  std::vector<std::string> packageRoots(const std::string& name) const;

  /// Turns a URDF file reference into an absolute, normalised path.
  /// Accepts `package://NAME/rest`, `file:///abs`, `file://rel`, absolute and
  /// relative paths; relative ones are taken relative to `relativeTo`.
  /// Does not check that the file exists.
  /// @throws qmp::InputError for an unknown package (naming it and the
  /// folders searched) or an unsupported URI scheme. The message does not
  /// name the URDF: callers prefix it.
  std::string resolve(const std::string& uri, const std::string& relativeTo) const;
};

/// The <name> of the package.xml in `dir`; empty if there is none or it
/// cannot be read.
std::string packageXmlName(const std::string& dir);

}  // namespace qmp::robot
