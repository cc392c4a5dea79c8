// Collision-checking benchmarks (issue 3, section 9); a measurement, not a
// test. Results and the commands that produced them: benchmarks/collision.md.
//
// BM_ValidityChecks/<robot>: SpaceInformation::isValid of the full robot
//   (bounds, forward kinematics, self-collision and the world) on states
//   drawn uniformly at random before the timed loop, in the world of
//   bench/collision_<robot>.yaml (a 996-triangle bookshelf mesh).
//   items_per_second is checks per second; `valid` is the share of valid
//   states.
// BM_BaxterPlanningShare/<seed>: plans benchmarks/baxter/baxter.yaml with
//   QMP, with every level's validity checker wrapped in one that times each
//   isValid call. `in_isValid` is the time inside isValid over the solve
//   time; the motion validators call si->isValid, so motion checks are
//   included. The certificate's checks (its own SpaceInformation, called by
//   QMP during solve) are timed apart: `with_cert` adds them.
//   `in_isValid_min` subtracts the clock reads' own cost from every call.
//
// BM_ValidityChecks/double-l and BM_MotionChecks/double-l: the same on
//   examples/double_l.yaml's full level (boxes only, so the fixed cost of a
//   check shows), and DisplacementMotionValidator::checkMotion from each
//   drawn state 5 % of the way towards the next one (items: motions).
//
// The Baxter and Panda runs read their robots from ../shared/assets and are
// skipped, with a message, when those are missing.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/collision/mesh.h"
#include "qmp/collision/world.h"
#include "qmp/problem/build.h"
#include "qmp/problem/planner_factory.h"
#include "qmp/robot/model.h"
#include "qmp/spaces/owned_state.h"

namespace {

namespace ob = ompl::base;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kSource = QMP_SOURCE_DIR;
const std::string kShared = QMP_SHARED_DIR;

/// States drawn per robot; the timed loop cycles through them.
constexpr std::size_t kStates = 20000;

/// Why a benchmark cannot run (its robot is missing), or empty.
std::string missingAssets(const std::string& robot) {
  const std::string urdf = kShared + "/assets/" + robot + "/" + robot + ".urdf";
  if (fs::exists(urdf)) return {};
  return "skipped: " + urdf + " not found (the benchmark reads ../shared beside the repository)";
}

qmp::problem::Problem load(const std::string& file) {
  qmp::problem::BuildOptions options;
  options.nestingSamples = 0;  // the nesting check is not what is measured
  return qmp::problem::loadProblemFile(file, options);
}

std::size_t worldTriangles(const qmp::problem::Problem& problem) {
  std::size_t n = 0;
  for (const auto& o : problem.scene->world->obstacles())
    if (o.shape.mesh) n += o.shape.mesh->triangles.size();
  return n;
}

/// Triangles of the robot's collision meshes (primitives not counted).
std::size_t robotTriangles(const qmp::robot::Model& model) {
  qmp::collision::MeshCache cache;
  std::size_t n = 0;
  for (const auto& link : model.links)
    for (const auto& g : link.collision)
      if (g.kind == qmp::robot::Geometry::Kind::Mesh)
        n += cache.load(g.meshPath, g.scale)->triangles.size();
  return n;
}

/// A problem and states drawn uniformly from its full robot's space,
/// loaded once per robot and kept for every repetition.
struct Sampled {
  qmp::problem::Problem problem;
  std::vector<qmp::spaces::OwnedState> states;
  std::size_t worldTriangles{0}, robotTriangles{0};
};

/// The problem file of a benchmark's robot.
std::string problemFile(const std::string& robot) {
  if (robot == "double-l") return kSource + "/examples/double_l.yaml";
  return kSource + "/bench/collision_" + robot + ".yaml";
}

const Sampled& sampled(const std::string& robot) {
  static std::map<std::string, std::unique_ptr<Sampled>> cache;
  auto& entry = cache[robot];
  if (!entry) {
    entry = std::make_unique<Sampled>();
    entry->problem = load(problemFile(robot));
    const ob::SpaceInformationPtr& si = entry->problem.full();
    const ob::StateSamplerPtr sampler = si->allocStateSampler();
    for (std::size_t i = 0; i < kStates; ++i) {
      entry->states.emplace_back(si->getStateSpace());
      sampler->sampleUniform(entry->states.back().get());
    }
    entry->worldTriangles = worldTriangles(entry->problem);
    entry->robotTriangles = robotTriangles(*entry->problem.scene->model);
  }
  return *entry;
}

void BM_ValidityChecks(benchmark::State& state, const std::string& robot) {
  if (const std::string why = robot == "double-l" ? "" : missingAssets(robot); !why.empty()) {
    state.SkipWithError(why.c_str());
    return;
  }
  const Sampled& s = sampled(robot);
  const ob::SpaceInformation& si = *s.problem.full();
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const bool ok = si.isValid(s.states[i].get());
    benchmark::DoNotOptimize(ok);
    valid += ok ? 1 : 0;
    if (++i == s.states.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["valid"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
  state.counters["world_tris"] = static_cast<double>(s.worldTriangles);
  state.counters["robot_tris"] = static_cast<double>(s.robotTriangles);
  state.counters["links"] = static_cast<double>(s.problem.scene->model->links.size());
}

void BM_MotionChecks(benchmark::State& state, const std::string& robot) {
  const Sampled& s = sampled(robot);
  const ob::SpaceInformation& si = *s.problem.full();
  std::vector<qmp::spaces::OwnedState> ends;
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    ends.emplace_back(si.getStateSpace());
    si.getStateSpace()->interpolate(s.states[i].get(), s.states[(i + 1) % s.states.size()].get(),
                                    0.05, ends.back().get());
  }
  const ob::MotionValidator& mv = *si.getMotionValidator();
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const bool ok = mv.checkMotion(s.states[i].get(), ends[i].get());
    benchmark::DoNotOptimize(ok);
    valid += ok ? 1 : 0;
    if (++i == s.states.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["valid"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}

/// Time and calls inside one or more wrapped checkers. Atomic, because
/// OMPL allows checkers to be called from several threads.
struct CheckTime {
  std::atomic<std::int64_t> nanoseconds{0};
  std::atomic<std::int64_t> calls{0};
  double seconds() const { return static_cast<double>(nanoseconds.load()) * 1e-9; }
};

/// Forwards to the checker it replaces and times each isValid call.
class TimedChecker : public ob::StateValidityChecker {
 public:
  TimedChecker(const ob::SpaceInformationPtr& si, ob::StateValidityCheckerPtr inner,
               CheckTime& time)
      : ob::StateValidityChecker(si), inner_(std::move(inner)), time_(time) {
    specs_ = inner_->getSpecs();
  }

  bool isValid(const ob::State* state) const override {
    const Clock::time_point start = Clock::now();
    const bool valid = inner_->isValid(state);
    const auto elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start);
    time_.nanoseconds.fetch_add(elapsed.count(), std::memory_order_relaxed);
    time_.calls.fetch_add(1, std::memory_order_relaxed);
    return valid;
  }
  bool isValid(const ob::State* state, double& dist) const override {
    return inner_->isValid(state, dist);
  }
  double clearance(const ob::State* state) const override { return inner_->clearance(state); }

 private:
  ob::StateValidityCheckerPtr inner_;
  CheckTime& time_;
};

void wrap(const ob::SpaceInformationPtr& si, CheckTime& time) {
  si->setStateValidityChecker(
      std::make_shared<TimedChecker>(si, si->getStateValidityChecker(), time));
  si->setup();  // setStateValidityChecker marks the space information not set up
}

/// Cost of the two clock reads that each timed call adds, measured here.
double measureClockOverheadNs() {
  constexpr int kReads = 1000000;
  const Clock::time_point start = Clock::now();
  Clock::time_point last = start;
  for (int i = 0; i < kReads; ++i) last = Clock::now();
  benchmark::DoNotOptimize(last);
  return 2.0 * std::chrono::duration<double, std::nano>(last - start).count() / kReads;
}

/// Set by main before the runs.
double clockOverheadNs = 0.0;

void BM_BaxterPlanningShare(benchmark::State& state) {
  if (const std::string why = missingAssets("baxter"); !why.empty()) {
    state.SkipWithError(why.c_str());
    return;
  }
  const auto seed = static_cast<std::uint_fast32_t>(state.range(0));
  for (auto _ : state) {
    qmp::problem::Problem problem = load(kSource + "/benchmarks/baxter/baxter.yaml");
    CheckTime levels, certificate;
    for (const auto& level : problem.levels) wrap(level.si, levels);
    if (problem.certificateSi) wrap(problem.certificateSi, certificate);

    qmp::problem::PlannerOptions options;
    options.seed = seed;
    const ob::PlannerPtr planner = qmp::problem::makePlanner("qmp", problem, options);
    ompl::geometric::SimpleSetup setup(problem.full());
    setup.setStartAndGoalStates(problem.startState(), problem.goalState());
    setup.setPlanner(planner);
    setup.setup();  // outside the timed solve, as the planners' setup is

    const Clock::time_point start = Clock::now();
    const ob::PlannerStatus status =
        setup.solve(problem.timeLimit > 0.0 ? problem.timeLimit : 60.0);
    const double solve = std::chrono::duration<double>(Clock::now() - start).count();
    state.SetIterationTime(solve);

    state.counters["solved"] = status == ob::PlannerStatus::EXACT_SOLUTION ? 1.0 : 0.0;
    state.counters["solve_s"] = solve;
    state.counters["isValid_s"] = levels.seconds();
    state.counters["cert_s"] = certificate.seconds();
    state.counters["checks"] = static_cast<double>(levels.calls.load());
    state.counters["cert_checks"] = static_cast<double>(certificate.calls.load());
    state.counters["in_isValid"] = levels.seconds() / solve;
    state.counters["with_cert"] = (levels.seconds() + certificate.seconds()) / solve;
    // A lower bound: as if each timed call had also cost both clock reads.
    state.counters["in_isValid_min"] =
        (levels.seconds() - static_cast<double>(levels.calls.load()) * clockOverheadNs * 1e-9) /
        solve;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);  // before any RNG exists: the sampled states repeat
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (const std::string robot : {"panda", "baxter"}) {
    if (const std::string why = missingAssets(robot); !why.empty())
      std::cerr << "qmp_collision_bench: " << robot << ": " << why << '\n';
    benchmark::RegisterBenchmark(("BM_ValidityChecks/" + robot).c_str(), BM_ValidityChecks, robot);
  }
  benchmark::RegisterBenchmark("BM_ValidityChecks/double-l", BM_ValidityChecks, "double-l");
  benchmark::RegisterBenchmark("BM_MotionChecks/double-l", BM_MotionChecks, "double-l");
  benchmark::RegisterBenchmark("BM_BaxterPlanningShare", BM_BaxterPlanningShare)
      ->DenseRange(1, 5)
      ->Iterations(1)
      ->UseManualTime()
      ->Unit(benchmark::kSecond);
  clockOverheadNs = measureClockOverheadNs();
  std::cerr << "qmp_collision_bench: two clock reads cost " << clockOverheadNs
            << " ns per timed isValid call\n";
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
