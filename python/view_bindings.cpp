// qmp.write_view: the viewer's page (qmp/view/view.h) for a plan's result.
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "bindings.h"
#include "qmp/error.h"
#include "qmp/view/view.h"

namespace qmp::python {

namespace {

using json = nlohmann::json;

/// An attribute of a qmp.PlanResult as JSON, through Python's json module
/// (numpy arrays through tolist()); null if it is None.
json attrJson(const py::object& result, const char* name) {
  py::object value = result.attr(name);
  if (py::hasattr(value, "tolist")) value = value.attr("tolist")();
  const std::string text = py::str(py::module_::import("json").attr("dumps")(value));
  return json::parse(text);
}

/// The document of `qmp plan` that the page reads, from a qmp.PlanResult,
/// or a dict (the JSON that `qmp plan --output` wrote, loaded) as it is.
json planDoc(const py::object& result, bool roadmap) {
  if (py::isinstance<py::dict>(result)) {
    json doc = json::parse(std::string(py::str(py::module_::import("json").attr("dumps")(result))));
    if (!roadmap && doc.contains("levels") && doc["levels"].is_array())
      for (json& level : doc["levels"])
        if (level.is_object()) level.erase("roadmap");
    return doc;
  }
  if (!py::hasattr(result, "path") || !py::hasattr(result, "levels"))
    throw InputError("write_view: result: expected a qmp.PlanResult or the dict of 'qmp plan'");
  if (roadmap)
    throw InputError(
        "write_view: roadmap=True needs the levels' roadmaps, which a qmp.PlanResult does not "
        "keep: pass the dict of 'qmp plan --roadmap --output' (json.load) instead");
  json doc = json::object();
  for (const char* key : {"status", "planner", "seed", "time", "length", "certified", "reason"})
    doc[key] = attrJson(result, key);
  doc["waypoints"] = attrJson(result, "path");
  doc["levels"] = attrJson(result, "levels");
  return doc;
}

void writeView(const ProblemHandle& handle, const py::object& result, const std::string& path,
               bool roadmap) {
  const json doc = planDoc(result, roadmap);
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(handle->mutex);
    view::writeViewHtml(handle->problem, doc, path, "write_view: result", &warnings);
  }
  if (!warnings.empty()) {
    py::object warn = py::module_::import("warnings").attr("warn");
    for (const std::string& w : warnings) warn(w);
  }
}

}  // namespace

void bindView(py::module_& m) {
  m.def("write_view", &writeView, py::arg("problem"), py::arg("result"), py::arg("path"),
        py::arg("roadmap") = false,
        "Writes the viewer's page for result on problem to path: one self-contained HTML "
        "file (three.js included) that shows the robot moving along the path through its "
        "world. result is a qmp.PlanResult, or the dict of 'qmp plan --output' (json.load), "
        "whose levels' roadmaps are drawn with roadmap=True ('qmp plan --roadmap'). Raises "
        "qmp.InputError for a built-in problem (nothing to draw), a result that does not fit "
        "the problem, a path that cannot be written, or a qmp built without the viewer.");
}

}  // namespace qmp::python
