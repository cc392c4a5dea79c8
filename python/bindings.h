// The Python module qmp: what its source files share.
#pragma once

#include <memory>
#include <mutex>

#include <pybind11/pybind11.h>

#include "qmp/problem/problem.h"
#include "qmp/problem/race.h"

namespace qmp::python {

namespace py = pybind11;

/// A wired problem as Python holds it. Its checkers keep scratch space, so
/// queries on one problem take turns (`mutex`), with the GIL released.
struct PyProblem {
  explicit PyProblem(problem::Problem p, problem::ProblemSource s = nullptr)
      : problem(std::move(p)), source(std::move(s)) {}
  problem::Problem problem;
  /// Builds an independent copy (from the file or spec it came from), for
  /// the racers of plan(threads > 1).
  problem::ProblemSource source;
  std::mutex mutex;
};

using ProblemHandle = std::shared_ptr<PyProblem>;

/// qmp.write_view (view_bindings.cpp).
void bindView(py::module_& m);
/// qmp.Level, qmp.Problem, qmp.ProblemSpec, load, spec_from_dict, build.
void bindProblem(py::module_& m);
/// qmp.PlanResult, plan, bench.
void bindPlan(py::module_& m);

}  // namespace qmp::python
