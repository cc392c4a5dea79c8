#include "qmp/problem/race.h"

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <ompl/util/RandomNumbers.h>

#include "plan_detail.h"
#include "qmp/error.h"

namespace qmp::problem {

namespace {

/// What the racers share: the stop flag, the winner and the first error.
struct Finish {
  std::atomic<bool> done{false};
  std::mutex mutex;
  std::optional<unsigned> winner;
  std::exception_ptr error;

  void solved(unsigned racer) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!winner) winner = racer;
    done = true;
  }
  void failed(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = std::move(e);
    done = true;
  }
};

}  // namespace

PlanResult planRace(const Problem& problem, const ProblemSource& source,
                    const PlanRequest& request) {
  const unsigned n = request.threads == 0 ? 1 : request.threads;
  PlanRequest single = request;
  single.threads = 1;
  if (n == 1) return plan(problem, single);
  if (!source) throw InputError("planRace: threads > 1 needs a source of problem copies");

  const std::uint64_t seed =
      request.seed ? *request.seed
                   : (problem.seed ? *problem.seed : std::uint64_t{ompl::RNG::getSeed()});
  std::vector<std::shared_ptr<const Problem>> copies;
  copies.reserve(n - 1);
  for (unsigned i = 1; i < n; ++i) copies.push_back(std::make_shared<const Problem>(source()));

  Finish finish;
  std::vector<PlanResult> results(n);
  auto race = [&](unsigned racer) {
    PlanRequest mine = single;
    mine.seed = seed + racer;
    if (racer > 0) mine.progress = nullptr;  // one progress line, from racer 0
    const Problem& p = racer == 0 ? problem : *copies[racer - 1];
    try {
      ompl::base::PlannerPtr planner;
      const std::function<bool()>& cancel = request.cancel;
      results[racer] = detail::planWith(p, mine, planner, [&finish, &cancel] {
        return finish.done.load() || (cancel && cancel());
      });
      if (results[racer].solved()) finish.solved(racer);
    } catch (...) {
      finish.failed(std::current_exception());
    }
  };
  std::vector<std::thread> racers;
  racers.reserve(n);
  for (unsigned i = 0; i < n; ++i) racers.emplace_back(race, i);
  for (std::thread& t : racers) t.join();
  if (finish.error) std::rethrow_exception(finish.error);

  const unsigned winner = finish.winner.value_or(0);
  PlanResult out = std::move(results[winner]);
  out.threads = n;
  out.winner = winner;
  if (winner > 0 && out.plannerObject) {
    // The winner's planner keeps its problem copy (checkers, world) alive.
    struct Owner {
      std::shared_ptr<const Problem> problem;
      ompl::base::PlannerPtr planner;
    };
    auto owner = std::make_shared<Owner>(Owner{copies[winner - 1], out.plannerObject});
    out.plannerObject = ompl::base::PlannerPtr(owner, owner->planner.get());
  }
  return out;
}

}  // namespace qmp::problem
