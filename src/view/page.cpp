// The viewer's page: the scene's JSON and the bundled script filled into
// the page template, and written in full or not at all.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "qmp/error.h"
#include "qmp/markup.h"
#include "qmp/view/assets.h"
#include "qmp/view/scene.h"
#include "qmp/view/view.h"

namespace qmp::view {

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

/// `text` written to a temporary file beside `path`, then renamed over it;
/// the temporary file is removed if anything fails.
void writeWhole(const std::string& path, const std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("cannot write the page to '" + path + "': it is a directory");
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  bool written = false;
  {
    std::ofstream file(temporary, std::ios::binary);
    if (!file) throw InputError("cannot write the page to '" + path + "'");
    written = static_cast<bool>(file << text << std::flush);
  }
  if (!written || std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError("cannot write the page to '" + path + "'");
  }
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

std::string viewHtml(const problem::Problem& problem, const json& planDoc,
                     const std::string& source, std::vector<std::string>* warnings) {
  requireViewer();
  std::vector<std::string> found;
  json data;
  try {
    data = pageData(problem, planDoc, source, found);
  } catch (const json::exception& e) {
    // A field of an unexpected type, e.g. a level's name that is a number.
    throw InputError(source + ": unexpected content: " + e.what());
  }
  if (warnings)
    warnings->insert(warnings->end(), found.begin(), found.end());
  else
    for (const std::string& w : found) std::cerr << "qmp view: warning: " << w << std::endl;

  std::string title = "qmp: " + problem.name;
  if (planDoc.is_object() && planDoc.contains("planner") && planDoc["planner"].is_string())
    title += " (" + planDoc["planner"].get<std::string>() + ")";
  return fillTemplate(viewerPageTemplate(), {"@QMP_TITLE@", "@QMP_DATA@", "@QMP_SCRIPT@"},
                      {escapeMarkup(title), scriptSafeJson(data), viewerScript()});
}

void writeViewHtml(const problem::Problem& problem, const json& planDoc, const std::string& outHtml,
                   const std::string& source, std::vector<std::string>* warnings) {
  writeWhole(outHtml, viewHtml(problem, planDoc, source, warnings));
}

}  // namespace qmp::view
