// qmp.plan and qmp.bench: the queries, run with the GIL released.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "qmp/bench/benchmark.h"
#include "qmp/error.h"
#include "qmp/problem/plan.h"
#include "qmp/problem/queries.h"
#include "qmp/problem/race.h"

namespace qmp::python {

namespace {

/// Waypoints as an N x dim array of float64 (0 x dim for no path).
py::array_t<double> toArray(const std::vector<std::vector<double>>& waypoints,
                            std::size_t dimension) {
  py::array_t<double> array({waypoints.size(), dimension});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t i = 0; i < waypoints.size(); ++i)
    for (std::size_t j = 0; j < dimension && j < waypoints[i].size(); ++j)
      view(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = waypoints[i][j];
  return array;
}

/// Parameter values as OMPL's ParamSet reads them: True/False as 1/0, the
/// rest as str() writes them.
std::map<std::string, std::string> paramStrings(const py::dict& params) {
  std::map<std::string, std::string> out;
  for (const auto& [key, value] : params) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value))
      out[name] = value.cast<bool>() ? "1" : "0";
    else
      out[name] = py::str(value);
  }
  return out;
}

/// A Python callable called from the planner's progress thread: it takes
/// the GIL, and is held through a shared_ptr so that copies of the
/// std::function never touch Python reference counts without the GIL.
std::function<void(const std::string&)> progressCallback(const py::object& callback) {
  if (callback.is_none()) return nullptr;
  auto held = std::shared_ptr<py::object>(new py::object(callback), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  return [held](const std::string& line) {
    py::gil_scoped_acquire gil;
    try {
      (*held)(line);
    } catch (py::error_already_set& e) {
      e.discard_as_unraisable("qmp.plan progress callback");
    }
  };
}

/// Runs `work` on a thread of its own while the calling thread, which holds
/// the GIL on entry, waits with the GIL released and takes it every 50 ms to
/// run Python's signal handlers (PyErr_CheckSignals: Python runs them only
/// in its main thread, and only when asked while C++ runs). When one raises
/// (Ctrl-C: KeyboardInterrupt), `cancel` is set, the work (which looks at
/// it) is waited for, and the exception is raised.
template <class T>
T interruptible(std::atomic<bool>& cancel, const std::function<T()>& work) {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::optional<T> result;
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      result.emplace(work());
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    done = true;
    finished.notify_all();
  });
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        // The exception stays set in this thread's state until raised below.
        interrupted = PyErr_CheckSignals() != 0;
      }
      if (interrupted) cancel = true;
      lock.lock();
    }
  }
  worker.join();
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

struct PyPlanResult {
  problem::PlanResult result;
  std::size_t dimension{0};
};

void bindResult(py::module_& m) {
  py::class_<PyPlanResult>(m, "PlanResult", "The outcome of qmp.plan.")
      .def_property_readonly(
          "solved", [](const PyPlanResult& r) { return r.result.solved(); }, "Solved and certified")
      .def_property_readonly("status", [](const PyPlanResult& r) { return r.result.status; })
      .def_property_readonly("reason", [](const PyPlanResult& r) { return r.result.reason; })
      .def_property_readonly(
          "path", [](const PyPlanResult& r) { return toArray(r.result.path, r.dimension); },
          "The reported path, N x dim (simplified if that certified)")
      .def_property_readonly(
          "raw_path", [](const PyPlanResult& r) { return toArray(r.result.rawPath, r.dimension); },
          "The planner's own path, N x dim")
      .def_property_readonly("length", [](const PyPlanResult& r) { return r.result.length; })
      .def_property_readonly("raw_length", [](const PyPlanResult& r) { return r.result.rawLength; })
      .def_property_readonly(
          "time", [](const PyPlanResult& r) { return r.result.time; }, "Seconds the planner ran")
      .def_property_readonly("simplified",
                             [](const PyPlanResult& r) { return r.result.simplified; })
      .def_property_readonly("simplify_time",
                             [](const PyPlanResult& r) { return r.result.simplifyTime; })
      .def_property_readonly("simplify_note",
                             [](const PyPlanResult& r) { return r.result.simplifyNote; })
      .def_property_readonly("certified", [](const PyPlanResult& r) { return r.result.certified; })
      .def_property_readonly(
          "certificate_resolution",
          [](const PyPlanResult& r) { return r.result.certificateResolution; }, "Metres")
      .def_property_readonly("planner", [](const PyPlanResult& r) { return r.result.planner; })
      .def_property_readonly("time_limit", [](const PyPlanResult& r) { return r.result.timeLimit; })
      .def_property_readonly("seed", [](const PyPlanResult& r) { return r.result.seed; })
      .def_property_readonly(
          "threads", [](const PyPlanResult& r) { return r.result.threads; },
          "Planners raced (plan(threads=N)); 1 without a race")
      .def_property_readonly(
          "winner", [](const PyPlanResult& r) { return r.result.winner; },
          "The index of the racer reported; its seed is `seed`")
      .def_property_readonly(
          "levels",
          [](const PyPlanResult& r) {
            py::list levels;
            for (const problem::LevelStatistics& l : r.result.levels) {
              py::dict level;
              level["name"] = l.name;
              level["vertices"] = l.vertices;
              level["edges"] = l.edges ? py::object(py::int_(*l.edges)) : py::object(py::none());
              levels.append(level);
            }
            return levels;
          },
          "Per level: {'name', 'vertices', 'edges'} (edges None for QRRT)")
      .def("__repr__", [](const PyPlanResult& r) {
        std::string text = "<qmp.PlanResult " + r.result.planner + ": " + r.result.status;
        if (r.result.length) text += ", length " + std::to_string(*r.result.length);
        return text + ">";
      });
}

/// A list of (start, goal) pairs or of dicts {name, start, goal}.
std::vector<problem::Query> queriesOf(const py::sequence& items) {
  std::vector<problem::Query> queries;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const py::object item = items[i];
    const std::string where = "plan_queries: queries[" + std::to_string(i) + "]";
    problem::Query q;
    q.name = "query " + std::to_string(i + 1);
    try {
      if (py::isinstance<py::dict>(item)) {
        const py::dict d = item.cast<py::dict>();
        if (d.contains("name")) q.name = py::str(d["name"]);
        if (!d.contains("start") || !d.contains("goal"))
          throw InputError(where + ": needs the keys 'start' and 'goal'");
        q.start = d["start"].cast<std::vector<double>>();
        q.goal = d["goal"].cast<std::vector<double>>();
      } else {
        const auto pair = item.cast<std::pair<std::vector<double>, std::vector<double>>>();
        q.start = pair.first;
        q.goal = pair.second;
      }
    } catch (const py::cast_error&) {
      throw InputError(where + ": expected (start, goal) or {'start', 'goal'} of numbers");
    }
    queries.push_back(std::move(q));
  }
  return queries;
}

problem::PlanRequest requestOf(std::optional<std::string> planner, std::optional<double> timeLimit,
                               std::optional<std::uint64_t> seed, const py::dict& params,
                               bool simplify) {
  problem::PlanRequest request;
  request.planner = std::move(planner);
  request.timeLimit = timeLimit;
  request.seed = seed;
  request.params = paramStrings(params);
  request.simplify = simplify;
  return request;
}

py::list planQueries(const ProblemHandle& handle, const py::sequence& items,
                     std::optional<std::string> planner, std::optional<double> timeLimit,
                     std::optional<std::uint64_t> seed, const py::dict& params, bool simplify,
                     bool freshPlanner) {
  const std::vector<problem::Query> queries = queriesOf(items);
  const problem::PlanRequest request =
      requestOf(std::move(planner), timeLimit, seed, params, simplify);
  problem::QueriesOptions options;
  options.reusePlanner = !freshPlanner;
  problem::PlanRequest interruptibleRequest = request;
  std::atomic<bool> cancel{false};
  interruptibleRequest.cancel = [&cancel] { return cancel.load(std::memory_order_relaxed); };
  std::vector<problem::PlanResult> results =
      interruptible<std::vector<problem::PlanResult>>(cancel, [&] {
        std::lock_guard<std::mutex> lock(handle->mutex);
        return problem::planQueries(handle->problem, queries, interruptibleRequest, options);
      });
  py::list out;
  for (problem::PlanResult& r : results) {
    r.plannerObject.reset();
    out.append(PyPlanResult{std::move(r), handle->problem.start.size()});
  }
  return out;
}

PyPlanResult plan(const ProblemHandle& handle, std::optional<std::string> planner,
                  std::optional<double> timeLimit, std::optional<std::uint64_t> seed,
                  const py::dict& params, bool simplify, const py::object& progress,
                  unsigned threads) {
  problem::PlanRequest request = requestOf(std::move(planner), timeLimit, seed, params, simplify);
  request.threads = threads;
  request.progress = progressCallback(progress);
  std::atomic<bool> cancel{false};
  request.cancel = [&cancel] { return cancel.load(std::memory_order_relaxed); };
  PyPlanResult out;
  out.dimension = handle->problem.start.size();
  out.result = interruptible<problem::PlanResult>(cancel, [&] {
    std::lock_guard<std::mutex> lock(handle->mutex);
    return problem::planRace(handle->problem, handle->source, request);
  });
  out.result.plannerObject.reset();
  return out;
}

py::object bench(const ProblemHandle& handle, const std::vector<std::string>& planners,
                 unsigned runs, double timeLimit, std::optional<unsigned> seed,
                 const py::dict& params, bool simplify, const std::string& log,
                 const std::string& json) {
  bench::BenchOptions options;
  options.planners = planners;
  options.runs = runs;
  options.timeLimit = timeLimit;
  options.seed = seed;
  options.qmpParams = paramStrings(params);
  options.simplify = simplify;
  options.logPath = log;
  options.jsonPath = json;
  options.quiet = true;
  std::string summary;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(handle->mutex);
    summary = bench::toJson(bench::runBenchmark(handle->problem, options));
  }
  return py::module_::import("json").attr("loads")(summary);
}

}  // namespace

void bindPlan(py::module_& m) {
  bindResult(m);
  m.def("plan", &plan, py::arg("problem"), py::arg("planner") = py::none(),
        py::arg("time_limit") = py::none(), py::arg("seed") = py::none(),
        py::arg("params") = py::dict(), py::arg("simplify") = true,
        py::arg("progress") = py::none(), py::arg("threads") = 1u,
        "Plans one path: checks the start and goal, runs the planner, certifies, "
        "simplifies and certifies again, all within time_limit seconds. planner, "
        "time_limit and seed default to the problem file's (else qmp, 10 s, none). "
        "progress, if given, is called about once a second with a line of text. "
        "threads > 1 races that many planners seeded seed, seed+1, ... on copies of "
        "the problem rebuilt from its file or spec; the first certified path wins "
        "(result.winner), so the result depends on timing. Ctrl-C stops it within "
        "about 50 ms and raises KeyboardInterrupt. "
        "Raises qmp.InputError for an unknown planner or parameter.");
  m.def("plan_queries", &planQueries, py::arg("problem"), py::arg("queries"),
        py::arg("planner") = py::none(), py::arg("time_limit") = py::none(),
        py::arg("seed") = py::none(), py::arg("params") = py::dict(), py::arg("simplify") = true,
        py::arg("fresh_planner") = false,
        "Plans several queries, (start, goal) pairs or dicts {name, start, goal} in the "
        "order of problem.start, one after the other with one planner (QMP and PRM "
        "keep their roadmaps; fresh_planner=True makes a new one per query). "
        "time_limit applies to each query; Ctrl-C stops them and raises "
        "KeyboardInterrupt. Returns a list of qmp.PlanResult; a query whose start or "
        "goal is invalid gets that status. Raises qmp.InputError for a query that is "
        "not two lists of len(problem.start) numbers.");
  m.def("bench", &bench, py::arg("problem"),
        py::arg("planners") = std::vector<std::string>{"qmp", "prm", "rrtconnect"},
        py::arg("runs") = 10u, py::arg("time_limit") = 10.0, py::arg("seed") = py::none(),
        py::arg("params") = py::dict(), py::arg("simplify") = false, py::arg("log") = "",
        py::arg("json") = "",
        "Runs each planner `runs` times and returns the summary as a dict "
        "({'problem', 'time_limit', 'seed', 'planners': [...]}); log and json, if "
        "given, are where OMPL's benchmark log and the JSON summary are written. seed "
        "seeds ompl::RNG, which takes effect only before the first problem is loaded "
        "(see seed_global); the summary's seed is the one in effect.");
}

}  // namespace qmp::python
