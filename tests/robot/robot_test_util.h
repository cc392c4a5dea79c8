/// @file
/// @brief Helpers shared by the robot layer's tests: paths to the shared
/// robot assets, elementary transforms for hand-written FK chains, and a
/// temporary folder that removes itself.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

#include <Eigen/Geometry>

namespace qmp::robot::test {

inline std::string assetsDir() { return std::string(QMP_SHARED_DIR) + "/assets"; }

inline bool haveAssets() {
  std::error_code ec;
  return std::filesystem::is_directory(assetsDir(), ec);
}

/// Tests that read the shared robot models skip (only) when they are absent.
#define SKIP_WITHOUT_ASSETS()            \
  if (!::qmp::robot::test::haveAssets()) \
  GTEST_SKIP() << "no shared assets at " << ::qmp::robot::test::assetsDir()

inline Eigen::Isometry3d T(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
inline Eigen::Isometry3d Rx(double a) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
inline Eigen::Isometry3d Ry(double a) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()));
}
inline Eigen::Isometry3d Rz(double a) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}
/// URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z.
inline Eigen::Isometry3d Rpy(double r, double p, double y) { return Rz(y) * Ry(p) * Rx(r); }

/// A fresh folder under the system temp dir, removed with its contents.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("qmp_robot_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// Writes `text` to path/relative, creating folders; returns the full path.
  std::string write(const std::string& relative, const std::string& text) const {
    const std::filesystem::path file = path / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file.string();
  }
};

}  // namespace qmp::robot::test
