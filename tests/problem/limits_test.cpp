// Bounds and motion resolutions that would make motion checks take absurdly
// long are refused with one line naming the file and the field (the rules
// of src/problem/validate_limits.h).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "qmp/collision/motion_validator.h"
#include "qmp/error.h"
#include "qmp/problem/build.h"

namespace {

namespace fs = std::filesystem;
using Edits = std::vector<std::pair<std::string, std::string>>;

/// examples/double_l.yaml with each edit's first text replaced by its
/// second, written to a folder of its own as NAME.yaml.
fs::path doubleL(const Edits& edits, const std::string& name) {
  const std::string examples = std::string(QMP_SOURCE_DIR) + "/examples/";
  std::ifstream in(examples + "double_l.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Edits all = edits;
  all.emplace_back("urdf: double_l.urdf", "urdf: " + examples + "double_l.urdf");
  for (const auto& [from, to] : all) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const fs::path dir = fs::temp_directory_path() / ("qmp_limits_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / (name + ".yaml")) << text;
  return dir / (name + ".yaml");
}

/// The InputError of loading the edited problem, or "" if it builds.
std::string errorOf(const Edits& edits, const std::string& name) {
  const fs::path path = doubleL(edits, name);
  std::string what;
  try {
    qmp::problem::BuildOptions options;
    options.nestingSamples = 0;
    qmp::problem::loadProblemFile(path.string(), options);
  } catch (const qmp::InputError& e) {
    what = e.what();
  }
  fs::remove_all(path.parent_path());
  return what;
}

void expectOneLine(const std::string& e, const std::string& start, const std::string& part) {
  EXPECT_EQ(e.rfind(start, 0), 0u) << e;
  EXPECT_NE(e.find(part), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

const std::string kBounds = "bounds: {min: [-8, -8, -4], max: [8, 8, 4]}";
const std::string kPlanner = "planner:\n";

TEST(ProblemLimits, TheUneditedProblemBuilds) { EXPECT_EQ(errorOf({}, "plain"), ""); }

TEST(ProblemLimits, HugeBoundsAreRefusedNamingTheBounds) {
  expectOneLine(errorOf({{kBounds, "bounds: {min: [-1e300, -8, -4], max: [1e300, 8, 4]}"}}, "huge"),
                "huge.yaml: robot.bounds: ", "magnitude at most 1e+06");
}

TEST(ProblemLimits, InfiniteBoundsAreRefused) {
  const std::string e =
      errorOf({{kBounds, "bounds: {min: [-.inf, -8, -4], max: [8, 8, 4]}"}}, "inf");
  // The reader refuses it first, with the line and column.
  EXPECT_NE(e.find("inf.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.bounds.min[0]"), std::string::npos) << e;
}

TEST(ProblemLimits, ATinyMotionResolutionIsRefusedNamingIt) {
  expectOneLine(
      errorOf({{kPlanner, kPlanner + "  motion_resolution: 1e-9\n"}}, "tiny"),
      "tiny.yaml: planner.motion_resolution: ", "more than the 1e+06 one motion may take");
}

TEST(ProblemLimits, AResolutionLongerThanEveryMotionIsRefusedNamingIt) {
  expectOneLine(errorOf({{kPlanner, kPlanner + "  motion_resolution: 1e9\n"}}, "coarse"),
                "coarse.yaml: planner.motion_resolution: ",
                "no state between a motion's ends would ever be checked");
}

TEST(ProblemLimits, BoundsTooLongForTheDerivedResolutionAreRefused) {
  // 1e6 m of bounds at the derived resolution (millimetres) needs ~1e9 checks.
  expectOneLine(errorOf({{kBounds, "bounds: {min: [-1e6, -8, -4], max: [1e6, 8, 4]}"}}, "long"),
                "long.yaml: robot.bounds: ", "collision checks at the motion resolution");
}

TEST(ProblemLimits, AResolutionAtTheCapBuildsAndOneJustBelowDoesNot) {
  // Level 1 (a sphere in R^3) moves at most the bounds' diagonal; the body
  // (SE(3)) adds pi times its radius, well under the diagonal here.
  const double diagonal = std::sqrt(16.0 * 16.0 + 16.0 * 16.0 + 8.0 * 8.0);
  const double cap = qmp::collision::DisplacementMotionValidator::kMaxChecksPerMotion;
  std::ostringstream ok, tooFine;
  ok.precision(17);
  tooFine.precision(17);
  ok << kPlanner << "  motion_resolution: " << 2.0 * diagonal / cap << "\n";
  tooFine << kPlanner << "  motion_resolution: " << diagonal / cap * 0.999 << "\n";
  EXPECT_EQ(errorOf({{kPlanner, ok.str()}}, "ok"), "");
  expectOneLine(errorOf({{kPlanner, tooFine.str()}}, "fine"),
                "fine.yaml: planner.motion_resolution: ", "level 1");
}

}  // namespace
