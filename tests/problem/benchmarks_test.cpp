// The problem files of the paper's four experiments (benchmarks/): each
// loads, has the levels the paper gives it, and its start and goal are
// valid on every level. The real-robot files read ../shared and are skipped
// where it is missing.
#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include "qmp/problem/build.h"
#include "qmp/spaces/quotient_space.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;

namespace {

struct Scenario {
  std::string file;                  ///< relative to benchmarks/
  std::vector<unsigned> dimensions;  ///< of each level's space, coarse to fine
  std::string sharedAsset;           ///< a file under ../shared it needs, empty if none
};

std::ostream& operator<<(std::ostream& out, const Scenario& s) { return out << s.file; }

class BenchmarkProblem : public ::testing::TestWithParam<Scenario> {
 protected:
  void SetUp() override {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario& s = GetParam();
    if (!s.sharedAsset.empty() && !fs::exists(fs::path(QMP_SHARED_DIR) / s.sharedAsset)) {
      GTEST_SKIP() << "needs " << s.sharedAsset << " under " << QMP_SHARED_DIR;
    }
  }
  static std::string path(const Scenario& s) {
    return std::string(QMP_SOURCE_DIR) + "/benchmarks/" + s.file;
  }
};

/// Start and goal, projected down to level k (the last level is the full robot).
void expectValidOnEveryLevel(const qmp::problem::Problem& problem, const std::string& which,
                             const ob::ScopedState<>& full) {
  std::vector<ob::ScopedState<>> states{full};
  for (std::size_t k = problem.levels.size() - 1; k > 0; --k) {
    qmp::spaces::QuotientSpace quotient(problem.levels[k].si->getStateSpace(),
                                        problem.levels[k - 1].si->getStateSpace());
    ob::ScopedState<> lower(problem.levels[k - 1].si);
    quotient.project(states.back().get(), lower.get());
    states.push_back(lower);
  }
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::size_t k = problem.levels.size() - 1 - i;
    const auto& si = problem.levels[k].si;
    EXPECT_TRUE(si->satisfiesBounds(states[i].get())) << which << " on level " << k + 1;
    EXPECT_TRUE(si->isValid(states[i].get()))
        << which << " on level " << k + 1 << " (" << problem.levels[k].description << ")";
  }
}

TEST_P(BenchmarkProblem, LoadsWithThePapersLevelsAndAValidStartAndGoal) {
  const Scenario& s = GetParam();
  const auto problem = qmp::problem::loadProblemFile(path(s));
  ASSERT_EQ(problem.levels.size(), s.dimensions.size());
  for (std::size_t k = 0; k < s.dimensions.size(); ++k) {
    EXPECT_EQ(problem.levels[k].si->getStateDimension(), s.dimensions[k])
        << "level " << k + 1 << " (" << problem.levels[k].description << ")";
  }
  expectValidOnEveryLevel(problem, "start", problem.startState());
  expectValidOnEveryLevel(problem, "goal", problem.goalState());
  EXPECT_GT(problem.full()->distance(problem.startState().get(), problem.goalState().get()), 0.1);
}

const std::string kKuka = "assets/kuka_lwr/kuka_lwr.urdf";
const std::string kBaxter = "assets/baxter/baxter.urdf";

INSTANTIATE_TEST_SUITE_P(
    PaperExperiments, BenchmarkProblem,
    ::testing::Values(Scenario{"double_l/double_l.yaml", {3, 6}, ""},
                      Scenario{"double_l/double_l_auto.yaml", {3, 6}, ""},
                      Scenario{"snake/snake.yaml", {3, 6, 10}, ""},
                      Scenario{"snake/snake_auto.yaml", {3, 6, 10}, ""},
                      Scenario{"kuka/kuka_primitive.yaml", {5, 7}, ""},
                      Scenario{"kuka/kuka.yaml", {5, 7}, kKuka},
                      Scenario{"baxter/baxter_primitive.yaml", {5, 7, 12, 14}, ""},
                      Scenario{"baxter/baxter.yaml", {5, 7, 12, 14, 15}, kBaxter}),
    [](const ::testing::TestParamInfo<Scenario>& info) {
      std::string name = fs::path(info.param.file).stem().string();
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

}  // namespace
