// A benchmark whose runs end at a deadline, everything after the planner
// included. Private to bench/.
//
// ompl::tools::Benchmark looks at its time limit every 0.1 s only (it
// solves with a termination condition that a thread evaluates at that
// period, as the memory check reads /proc), and after each run it checks
// the path twice, simplifies it without a time limit when asked, checks it
// twice again and copies the planner's roadmap (PRM: 0.1 s for a 1 s run),
// none of which its limit bounds. BoundedBenchmark records the same
// experiment (the same run properties, common properties, setup and
// machine information and progress data, so that the log, the JSON and
// Planner Arena read it as before), but:
//
// - the planner's termination condition reads the clock at every look; the
//   memory limit is the one part looked at every 0.1 s;
// - the motion checks of the spaces given stop at the run's end
//   (spaces/motion_stop.h), also those of one long motion;
// - after the planner, the path's properties are computed only while the
//   run has time: a check that the end cut short is left out of the run
//   (an empty value in the log), the simplifier stops at the end;
// - QMP's, PRM's and RRTConnect's graph sizes come from their counts, not
//   a copy of their graphs (other planners: OMPL's PlannerData, as before);
// - the setup information leaves out what SimpleSetup::print measures by
//   sampling (1000 states and 1000 motions, seconds with huge bounds);
// - the machine's CPU information is left to the caller (OMPL runs `lscpu`
//   for it, 20 to 150 ms under load; runCampaign reads /proc/cpuinfo).
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

namespace qmp::bench::detail {

class BoundedBenchmark : public ompl::tools::Benchmark {
 public:
  using Clock = std::chrono::steady_clock;

  /// `checked`: the spaces whose motion checks end with a run.
  BoundedBenchmark(ompl::geometric::SimpleSetup& setup, const std::string& name,
                   std::vector<ompl::base::SpaceInformationPtr> checked);

  /// No run goes past `deadline`, whatever its own time limit leaves.
  void setDeadline(Clock::time_point deadline) { deadline_ = deadline; }
  /// The end of the run in progress (for the post-run event).
  Clock::time_point runEnd() const { return runEnd_; }

  void benchmark(const Request& req) override;

 private:
  void configure(const Request& req);
  /// What SimpleSetup::print says of the space, the query and the planners,
  /// less what it measures by sampling.
  std::string setupInfo() const;
  void runPlanner(std::size_t index, const Request& req);
  /// One run of planner `index`: its properties and progress data.
  void runOnce(std::size_t index, const Request& req);
  void pathProperties(RunProperties& run, bool simplify) const;
  void describePath(RunProperties& run, const std::string& prefix,
                    const std::string& correct) const;
  void graphProperties(RunProperties& run, const ompl::base::PlannerPtr& planner) const;
  bool timeLeft() const { return Clock::now() < runEnd_; }

  std::vector<ompl::base::SpaceInformationPtr> checked_;
  Clock::time_point deadline_{Clock::time_point::max()};
  Clock::time_point runEnd_{Clock::time_point::max()};
  unsigned long long memStart_{0};
};

}  // namespace qmp::bench::detail
