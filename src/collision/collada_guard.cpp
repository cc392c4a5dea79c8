#include "collada_guard.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <string>

#include <tinyxml2.h>

#include "qmp/error.h"

namespace qmp::collision::detail {
namespace {

bool isIndexList(const char* name) {
  return std::strcmp(name, "p") == 0 || std::strcmp(name, "vcount") == 0 ||
         std::strcmp(name, "v") == 0;
}

/// Whitespace-separated integers, signs allowed (assimp reads them as such).
bool integersOnly(const char* text) {
  for (const char* c = text; *c != '\0'; ++c) {
    const unsigned char u = static_cast<unsigned char>(*c);
    if (!std::isdigit(u) && !std::isspace(u) && u != '-' && u != '+') return false;
  }
  return true;
}

/// The first index-list element at or below `element` that holds a
/// non-integer token, or null. Iterative, so that deep files cannot
/// exhaust the stack.
const tinyxml2::XMLElement* firstBadList(const tinyxml2::XMLElement* root) {
  const tinyxml2::XMLElement* at = root;
  while (at != nullptr) {
    const char* text = at->GetText();
    if (isIndexList(at->Name()) && text != nullptr && !integersOnly(text)) return at;
    if (const tinyxml2::XMLElement* child = at->FirstChildElement()) {
      at = child;
      continue;
    }
    while (at != nullptr && at != root && at->NextSiblingElement() == nullptr)
      at = at->Parent() != nullptr ? at->Parent()->ToElement() : nullptr;
    at = (at == nullptr || at == root) ? nullptr : at->NextSiblingElement();
  }
  return nullptr;
}

}  // namespace

void checkColladaIndexLists(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".dae") return;
  tinyxml2::XMLDocument doc;
  // A file that is not well-formed XML is left to assimp, which says why.
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) return;
  if (const tinyxml2::XMLElement* bad = firstBadList(doc.RootElement()))
    throw InputError("mesh '" + path + "': <" + bad->Name() + "> on line " +
                     std::to_string(bad->GetLineNum()) +
                     " holds a token that is not an integer index");
}

}  // namespace qmp::collision::detail
