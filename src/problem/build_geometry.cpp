#include "build_geometry.h"

#include <algorithm>
#include <sstream>

namespace qmp::problem::detail {
namespace {

/// The certificate's step in a world in metres.
constexpr double kCertificateResolution = 0.002;
/// A world whose bounding box has a side longer than this many units is
/// taken as not being in metres (OMPL.app's worlds are in hundreds of units).
constexpr double kMetreWorldSide = 100.0;
/// The certificate's step is never below this fraction of its cap, so that
/// a sliver of a mesh cannot make certification take forever.
constexpr double kCertificateFloorFraction = 0.1;

}  // namespace

double certificationStep(const collision::World& world, const LevelRobot& robot,
                         std::vector<std::string>& notices) {
  double cap = kCertificateResolution;
  const bool metres =
      world.empty() || (world.bounds().upper - world.bounds().lower).maxCoeff() <= kMetreWorldSide;
  const double robotSize = 2.0 * robot.reach.baseRadius;
  if (!metres && robotSize > 0.0) cap = kCertificateResolution * robotSize;
  const double thinnest = std::min(robot.thinnest, world.thinnestPart());
  const double step = std::max(kCertificateFloorFraction * cap, std::min(cap, thinnest));
  if (!metres) {
    std::ostringstream note;
    note << "the world is larger than " << kMetreWorldSide
         << " units, so not taken as metres: certified at " << step << " units ("
         << step / robotSize << " of the robot's size)";
    notices.push_back(note.str());
  }
  return step;
}

void noteWorldOutsideBounds(const collision::World& world, const Eigen::Vector3d& lower,
                            const Eigen::Vector3d& upper, int axes,
                            std::vector<std::string>& notices) {
  if (world.empty()) return;
  const auto& wb = world.bounds();
  bool overlap = true;
  for (int i = 0; i < axes; ++i) {
    overlap = overlap && wb.lower[i] <= upper[i] && wb.upper[i] >= lower[i];
  }
  if (overlap) return;
  std::ostringstream note;
  note << "the world's box [" << wb.lower.transpose() << "] - [" << wb.upper.transpose()
       << "] does not overlap the robot's bounds [" << lower.transpose() << "] - ["
       << upper.transpose() << "]: check the world's units and up axis";
  notices.push_back(note.str());
}

}  // namespace qmp::problem::detail
