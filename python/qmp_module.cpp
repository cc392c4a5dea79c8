// The Python module qmp: problems (files, built-ins, dictionaries), plans
// and benchmarks, over the C++ library. See docs/api.md.
#include <optional>
#include <string>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "qmp/error.h"
#include "qmp/problem/build.h"
#include "qmp/problem/builtin.h"
#include "qmp/problem/load.h"
#include "qmp/problem/planner_factory.h"
#include "qmp/problem/spec_yaml.h"
#include "qmp/spaces/quotient_space.h"
#include "qmp/version.h"

namespace qmp::python {

namespace {

const char* baseName(robot::BaseType base) {
  switch (base) {
    case robot::BaseType::Fixed:
      return "fixed";
    case robot::BaseType::Planar:
      return "planar";
    case robot::BaseType::Floating:
      return "floating";
  }
  return "fixed";
}

/// A problem dictionary is a problem file's document (docs/problem-format.md)
/// as Python data: it goes through the file reader as JSON, so that it is
/// checked as strictly and its errors name the same fields.
problem::ProblemSpec specFromDict(const py::dict& document, const std::string& baseDir,
                                  const std::string& source) {
  const py::object dumps = py::module_::import("json").attr("dumps");
  std::string text;
  try {
    text = py::cast<std::string>(dumps(document));
  } catch (const py::error_already_set& e) {
    throw InputError(source + ": not a problem document of plain data (" +
                     std::string(py::str(e.value())) + ")");
  }
  return problem::readProblemYaml(text, source, baseDir);
}

ProblemHandle buildHandle(const problem::ProblemSpec& spec,
                          const std::vector<std::string>& packagePath,
                          std::optional<double> delta) {
  problem::BuildOptions options;
  options.packagePath = packagePath;
  options.delta = delta;
  std::optional<problem::Problem> built;
  {
    py::gil_scoped_release release;
    built = problem::buildProblem(spec, options);
  }
  return std::make_shared<PyProblem>(
      std::move(*built), [spec, options] { return problem::buildProblem(spec, options); });
}

void bindLevel(py::module_& m) {
  py::class_<problem::Level>(m, "Level", "One level M_k of a problem, coarse to fine.")
      .def_readonly("name", &problem::Level::name)
      .def_property_readonly(
          "kind", [](const problem::Level& l) { return std::string(problem::kindName(l.kind)); },
          "builtin, sphere, disk, subset, urdf or full")
      .def_property_readonly(
          "space",
          [](const problem::Level& l) { return spaces::describeSpace(*l.si->getStateSpace()); },
          "The level's space, e.g. 'SE3' or 'R3'")
      .def_property_readonly(
          "dimension",
          [](const problem::Level& l) { return l.si->getStateSpace()->getDimension(); })
      .def_readonly("description", &problem::Level::description)
      .def_readonly("resolution", &problem::Level::resolution,
                    "Motion-check resolution, metres of displacement")
      .def_readonly("nesting", &problem::Level::nesting,
                    "The nesting check of this level in the next, in words (empty: unchecked)")
      .def("__repr__", [](const problem::Level& l) {
        return "<qmp.Level " + l.name + " " + problem::kindName(l.kind) + " " +
               spaces::describeSpace(*l.si->getStateSpace()) + ">";
      });
}

void bindProblemClass(py::module_& m) {
  py::class_<PyProblem, ProblemHandle>(m, "Problem", "A wired planning problem.")
      .def_property_readonly("name", [](const PyProblem& p) { return p.problem.name; })
      .def_property_readonly("levels", [](const PyProblem& p) { return p.problem.levels; })
      .def_property_readonly("start", [](const PyProblem& p) { return p.problem.start; })
      .def_property_readonly("goal", [](const PyProblem& p) { return p.problem.goal; })
      .def_property_readonly("dimension", [](const PyProblem& p) { return p.problem.start.size(); })
      .def_property_readonly("coordinate_names",
                             [](const PyProblem& p) { return p.problem.coordinateNames; })
      .def_property_readonly("notices", [](const PyProblem& p) { return p.problem.notices; })
      .def_property_readonly("source_path", [](const PyProblem& p) { return p.problem.sourcePath; })
      .def_property_readonly(
          "planner", [](const PyProblem& p) { return p.problem.plannerName; },
          "The problem file's planner ('' if none)")
      .def_property_readonly(
          "time_limit",
          [](const PyProblem& p) -> std::optional<double> {
            if (p.problem.timeLimit > 0.0) return p.problem.timeLimit;
            return std::nullopt;
          },
          "The problem file's time limit (None if none)")
      .def_property_readonly("seed", [](const PyProblem& p) { return p.problem.seed; })
      .def("__repr__", [](const PyProblem& p) {
        return "<qmp.Problem " + p.problem.name + ": " + std::to_string(p.problem.levels.size()) +
               " levels, dimension " + std::to_string(p.problem.start.size()) + ">";
      });
}

void bindSpec(py::module_& m) {
  py::class_<problem::ProblemSpec>(m, "ProblemSpec",
                                   "A checked problem description, not built yet.")
      .def_readonly("name", &problem::ProblemSpec::name)
      .def_readonly("source", &problem::ProblemSpec::sourcePath)
      .def_property_readonly("urdf", [](const problem::ProblemSpec& s) { return s.robot.urdf; })
      .def_property_readonly(
          "base", [](const problem::ProblemSpec& s) { return std::string(baseName(s.robot.base)); })
      .def_property_readonly("obstacles",
                             [](const problem::ProblemSpec& s) { return s.world.size(); })
      .def_property_readonly(
          "levels",
          [](const problem::ProblemSpec& s) -> std::optional<std::size_t> {
            if (s.autoLevels) return std::nullopt;
            return s.levels.size();
          },
          "The number of levels given (None: automatic)");
}

}  // namespace

void bindProblem(py::module_& m) {
  bindLevel(m);
  bindProblemClass(m);
  bindSpec(m);
  m.def(
      "load",
      [](const std::string& pathOrBuiltin, const std::vector<std::string>& packagePath,
         std::optional<double> delta) {
        problem::LoadOptions options;
        options.packagePath = packagePath;
        options.delta = delta;
        std::optional<problem::Problem> loaded;
        {
          py::gil_scoped_release release;
          loaded = problem::load(pathOrBuiltin, options);
        }
        return std::make_shared<PyProblem>(std::move(*loaded), [pathOrBuiltin, options] {
          return problem::load(pathOrBuiltin, options);
        });
      },
      py::arg("path_or_builtin"), py::arg("package_path") = std::vector<std::string>{},
      py::arg("delta") = py::none(),
      "Loads a problem file (.yaml, .yml, OMPL.app .cfg) or a built-in problem "
      "('builtin:hypercube-6'). Raises qmp.InputError for bad input.");
  m.def(
      "spec_from_dict",
      [](const py::dict& document, const std::string& baseDir, const std::string& source) {
        return specFromDict(document, baseDir, source);
      },
      py::arg("document"), py::arg("base_dir") = ".", py::arg("source") = "problem dict",
      "Checks a problem given as a dictionary with the keys of a problem file "
      "(robot, levels, world, start, goal, planner); relative paths are resolved "
      "against base_dir.");
  m.def("build", &buildHandle, py::arg("spec"),
        py::arg("package_path") = std::vector<std::string>{}, py::arg("delta") = py::none(),
        "Builds a qmp.ProblemSpec into a qmp.Problem.");
  m.def(
      "build",
      [](const py::dict& document, const std::string& baseDir,
         const std::vector<std::string>& packagePath, std::optional<double> delta) {
        return buildHandle(specFromDict(document, baseDir, "problem dict"), packagePath, delta);
      },
      py::arg("document"), py::arg("base_dir") = ".",
      py::arg("package_path") = std::vector<std::string>{}, py::arg("delta") = py::none(),
      "Checks and builds a problem dictionary (see spec_from_dict).");
  m.def("builtin_names", &problem::builtinNames);
  m.def("planner_names", &problem::plannerNames);
}

}  // namespace qmp::python

PYBIND11_MODULE(qmp, m) {
  namespace py = pybind11;
  m.doc() = "qmp: the Quotient-space roadMap Planner (Orthey, Escande, Yoshida, IROS 2018)";
  m.attr("__version__") = QMP_VERSION_STRING;
  py::register_exception<qmp::InputError>(m, "InputError", PyExc_ValueError);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  m.def(
      "set_verbose",
      [](bool verbose) {
        ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
      },
      py::arg("verbose") = true, "Show OMPL's informational messages (default: warnings only).");
  m.def(
      "seed_global", [](unsigned seed) { ompl::RNG::setSeed(seed); }, py::arg("seed"),
      "Seeds ompl::RNG, which the planners other than qmp draw from. It takes effect "
      "only before the first problem is loaded.");
  qmp::python::bindView(m);
  qmp::python::bindProblem(m);
  qmp::python::bindPlan(m);
}
