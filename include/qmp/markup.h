/// @file
/// @brief Escaping text for HTML and SVG (XML) pages that qmp writes.
#pragma once

#include <string>

namespace qmp {

/// `text` with & < > " and ' replaced by their entities, safe inside an
/// element or a quoted attribute of HTML or XML.
inline std::string escapeMarkup(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace qmp
