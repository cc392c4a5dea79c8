#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output_file.h"
#include "qmp/error.h"
#include "qmp/markup.h"
#include "qmp/problem/build.h"
#include "view.h"
#include "view_assets.h"
#include "view_scene.h"

namespace qmp::cli {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

/// JSON that cannot end the <script> element it sits in: "</" becomes the
/// equivalent escape "<\/".
std::string scriptSafeJson(const json& data) {
  const std::string text = data.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

/// The template with its markers filled, in one pass, so that a value that
/// happens to contain a marker stays as it is.
std::string fillTemplate(const std::string& page, const std::vector<std::string>& markers,
                         const std::vector<std::string>& values) {
  std::string out;
  std::size_t from = 0;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const std::size_t at = page.find(markers[i], from);
    if (at == std::string::npos)
      throw std::logic_error("the viewer's page template lacks " + markers[i] + " in order");
    out.append(page, from, at - from);
    out += values[i];
    from = at + markers[i].size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

void writePage(const problem::Problem& problem, const json& result, const std::string& source,
               const std::string& outHtml) {
  requireViewer();
  std::vector<std::string> warnings;
  json data;
  try {
    data = view::pageData(problem, result, source, warnings);
  } catch (const json::exception& e) {
    // A field of an unexpected type, e.g. a level's name that is a number.
    throw InputError(source + ": unexpected content: " + e.what());
  }
  for (const std::string& w : warnings) std::cerr << "qmp view: warning: " << w << std::endl;

  std::string title = "qmp: " + problem.name;
  if (result.is_object() && result.contains("planner") && result["planner"].is_string())
    title += " (" + result["planner"].get<std::string>() + ")";
  const std::string page =
      fillTemplate(viewerPageTemplate(), {"@QMP_TITLE@", "@QMP_DATA@", "@QMP_SCRIPT@"},
                   {escapeMarkup(title), scriptSafeJson(data), viewerScript()});

  OutputFile(outHtml, "the page").commit(page);
}

/// The problem file a result names: `problem_file`, else `problem`, each
/// tried as given (relative to the working folder) and then relative to the
/// result's folder, where a result moved together with its problem sits.
std::string problemFileOf(const json& result, const std::string& resultPath) {
  std::vector<std::string> names;
  for (const char* key : {"problem_file", "problem"})
    if (result.contains(key) && result[key].is_string()) names.push_back(result[key]);
  if (names.empty())
    throw InputError(resultPath + ": no 'problem_file' or 'problem' field; give --problem");
  const fs::path folder = fs::path(resultPath).parent_path();
  std::error_code ec;
  for (const std::string& name : names) {
    if (name.rfind("builtin:", 0) == 0)
      throw InputError(resultPath + ": problem '" + name +
                       "' is a built-in problem, which has no robot or world to draw; plan a "
                       "problem file to view it");
    for (const fs::path& candidate : {fs::path(name), folder / name})
      if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  throw InputError(resultPath + ": problem file '" + names.front() +
                   "' not found (relative to the working folder or to the result); "
                   "give it with --problem");
}

}  // namespace

void requireViewer(const problem::Problem* problem) {
  if (!viewerAvailable())
    throw InputError(
        "this qmp was built without the viewer: Node.js and npm were not found when it was "
        "built (install them, then reconfigure and rebuild qmp)");
  if (problem && !problem->scene)
    throw InputError("problem '" + problem->name +
                     "' is a built-in problem, which has no robot or world to draw; plan a "
                     "problem file to view it");
}

void writeViewHtml(const problem::Problem& problem, const json& result,
                   const std::string& outHtml) {
  writePage(problem, result, "the plan's result", outHtml);
}

int runView(const std::string& resultJson, const std::string& outHtml,
            const std::string& problemPath) {
  std::error_code ec;
  if (fs::is_directory(resultJson, ec))
    throw InputError(resultJson + ": is a directory, not a result written by 'qmp plan'");
  requireViewer();
  std::ifstream in(resultJson, std::ios::binary);
  if (!in) throw InputError("cannot read '" + resultJson + "'");
  json result;
  try {
    result = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(resultJson + ": not valid JSON: " + e.what());
  }
  if (!result.is_object()) throw InputError(resultJson + ": expected a JSON object");

  const std::string problemFile =
      problemPath.empty() ? problemFileOf(result, resultJson) : problemPath;
  problem::BuildOptions options;
  options.nestingSamples = 0;  // the plan has checked it; the page only draws
  const problem::Problem problem = problem::loadProblemFile(problemFile, options);
  writePage(problem, result, fs::path(resultJson).filename().string(), outHtml);

  const auto bytes = fs::file_size(outHtml, ec);
  std::ostringstream line;
  line << "qmp view: wrote " << outHtml;
  if (!ec) line << " (" << (bytes + 512) / 1024 << " KiB)";
  std::cout << line.str() << std::endl;
  return 0;
}

}  // namespace qmp::cli
