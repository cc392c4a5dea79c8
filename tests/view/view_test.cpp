// The viewer's page built by the library: the scene's JSON for a seeded
// plan of examples/double_l.yaml, with its levels' roadmaps, and the page.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "qmp/error.h"
#include "qmp/problem/build.h"
#include "qmp/problem/builtin.h"
#include "qmp/problem/plan.h"
#include "qmp/view/roadmap.h"
#include "qmp/view/scene.h"
#include "qmp/view/view.h"

namespace {

using namespace qmp;
using json = nlohmann::json;

const std::string kDoubleL = std::string(QMP_SOURCE_DIR) + "/examples/double_l.yaml";

/// The parts of `qmp plan`'s document that the page reads.
nlohmann::ordered_json planDoc(const problem::PlanResult& out) {
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (const problem::LevelStatistics& l : out.levels)
    levels.push_back({{"name", l.name}, {"vertices", l.vertices}});
  return {{"status", out.status},
          {"planner", out.planner},
          {"seed", out.seed},
          {"waypoints", out.path},
          {"levels", levels}};
}

/// One seeded plan of the double L, with its roadmaps, shared by the tests.
struct Planned {
  Planned() : problem(problem::loadProblemFile(kDoubleL)) {
    problem::PlanRequest request;
    request.seed = 1;  // the file's time limit (60 s) bounds it; seeded QMP solves it
    result = problem::plan(problem, request);
    doc = planDoc(result);
    roadmaps = view::addRoadmaps(doc, *result.plannerObject, problem);
  }
  problem::Problem problem;
  problem::PlanResult result;
  nlohmann::ordered_json doc;
  bool roadmaps{false};
};

class View : public ::testing::Test {
 protected:
  View()
      : planned_(planned()),
        problem_(&planned_.problem),
        result_(&planned_.result),
        doc_(&planned_.doc),
        roadmaps_(planned_.roadmaps) {}
  static Planned& planned() {
    static Planned p;
    return p;
  }
  Planned& planned_;
  const problem::Problem* problem_;
  const problem::PlanResult* result_;
  const nlohmann::ordered_json* doc_;
  bool roadmaps_;
};

TEST_F(View, SeededPlanOfTheDoubleLSolves) {
  ASSERT_TRUE(result_->solved()) << result_->status << ": " << result_->reason;
  EXPECT_EQ(result_->planner, "qmp");
  EXPECT_GE(result_->path.size(), 2u);
}

TEST_F(View, RoadmapsComeFromThePlannersLevels) {
  ASSERT_TRUE(roadmaps_);
  const auto& levels = (*doc_)["levels"];
  ASSERT_EQ(levels.size(), problem_->levels.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const auto& roadmap = levels[k].at("roadmap");
    SCOPED_TRACE("level " + std::to_string(k));
    // Each level's start and goal, at least, and its vertex count as the planner reported.
    EXPECT_GE(roadmap.at("vertices").size(), 2u);
    EXPECT_EQ(roadmap.at("vertices").size(), levels[k].at("vertices").get<std::size_t>());
    for (const auto& v : roadmap.at("vertices")) ASSERT_EQ(v.size(), problem_->start.size());
    // The highlighted path runs from the level's start (0) to its goal (1).
    const auto& path = roadmap.at("path");
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front(), 0);
    EXPECT_EQ(path.back(), 1);
  }
}

TEST_F(View, SceneHoldsTheRobotWorldPathAndLevels) {
  std::vector<std::string> warnings;
  const json data = view::pageData(*problem_, *doc_, "the plan", warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(data.at("info").at("problem"), "double-l");
  EXPECT_EQ(data.at("info").at("planner"), "qmp");
  EXPECT_EQ(data.at("info").at("seed"), 1);
  EXPECT_FALSE(data.at("robot").at("links").empty());
  EXPECT_FALSE(data.at("robot").at("parts").empty());
  EXPECT_EQ(data.at("world").size(), 4u);  // the wall's four boxes around the hole
  // The double L is boxes: no meshes, each part a box on a drawn link.
  EXPECT_TRUE(data.at("meshes").empty());
  for (const json& part : data.at("robot").at("parts")) {
    EXPECT_EQ(part.at("kind"), "box");
    EXPECT_LT(part.at("link").get<std::size_t>(), data.at("robot").at("links").size());
  }
  for (const json& obstacle : data.at("world")) EXPECT_EQ(obstacle.at("kind"), "box");
  const json& frames = data.at("frames");
  EXPECT_EQ(frames.at("waypoints"), result_->path.size());
  // 20 frames per segment, so more frames than waypoints.
  EXPECT_GT(frames.at("count").get<std::size_t>(), result_->path.size());
  EXPECT_FALSE(frames.at("poses").get<std::string>().empty());
  EXPECT_FALSE(data.at("start").get<std::string>().empty());
  EXPECT_NE(data.at("start"), data.at("goal"));
  ASSERT_EQ(data.at("levels").size(), problem_->levels.size());
  for (const json& level : data.at("levels")) {
    EXPECT_EQ(level.at("roadmap").at("count"), level.at("vertices"));
    EXPECT_GE(level.at("roadmap").at("pathCount").get<std::size_t>(), 2u);
  }
}

TEST_F(View, WaypointsOfAnotherRobotAreRefused) {
  nlohmann::ordered_json doc = *doc_;
  doc["waypoints"] = {{1.0, 2.0}};
  std::vector<std::string> warnings;
  EXPECT_THROW(view::pageData(*problem_, doc, "the plan", warnings), InputError);
}

TEST_F(View, PageIsWrittenOrRefusedWithoutTheViewer) {
  const std::string out =
      (std::filesystem::temp_directory_path() / "qmp_view_test_page.html").string();
  std::filesystem::remove(out);
  if (!view::viewerAvailable()) {
    try {
      view::writeViewHtml(*problem_, *doc_, out);
      FAIL() << "a page was written without the viewer";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("built without the viewer"), std::string::npos);
    }
    EXPECT_FALSE(std::filesystem::exists(out));
    return;
  }
  view::writeViewHtml(*problem_, *doc_, out);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u) << page.substr(0, 80);
  EXPECT_NE(page.find("<title>qmp: double-l (qmp)</title>"), std::string::npos);
  EXPECT_EQ(page.find("@QMP_DATA@"), std::string::npos);
  EXPECT_EQ(page, view::viewHtml(*problem_, *doc_));
  std::filesystem::remove(out);
}

TEST(ViewBuiltin, BuiltinProblemHasNothingToDraw) {
  const problem::Problem builtin = problem::makeBuiltin("builtin:double-l");
  EXPECT_THROW(view::requireViewer(&builtin), InputError);
  std::vector<std::string> warnings;
  EXPECT_THROW(view::pageData(builtin, json::object(), "the plan", warnings), InputError);
}

}  // namespace
