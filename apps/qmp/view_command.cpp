#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "qmp/error.h"
#include "qmp/problem/build.h"
#include "qmp/view/view.h"
#include "view.h"

namespace qmp::cli {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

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

int runView(const std::string& resultJson, const std::string& outHtml,
            const std::string& problemPath) {
  std::error_code ec;
  if (fs::is_directory(resultJson, ec))
    throw InputError(resultJson + ": is a directory, not a result written by 'qmp plan'");
  view::requireViewer();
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
  std::vector<std::string> warnings;
  view::writeViewHtml(problem, result, outHtml, fs::path(resultJson).filename().string(),
                      &warnings);
  for (const std::string& w : warnings) std::cerr << "qmp view: warning: " << w << std::endl;

  const auto bytes = fs::file_size(outHtml, ec);
  std::ostringstream line;
  line << "qmp view: wrote " << outHtml;
  if (!ec) line << " (" << (bytes + 512) / 1024 << " KiB)";
  std::cout << line.str() << std::endl;
  return 0;
}

}  // namespace qmp::cli
