// The fixture of the bad-input tests, shared by the
// problem layer's tests and the CLI's: a problem of the 2R arm of
// tests/problem/data/errors/arm.urdf beside a post at y = 1.5, which builds.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace qmp::test {

/// The folder of the error fixtures, with a trailing slash.
inline const std::string kErrorData = std::string(QMP_SOURCE_DIR) + "/tests/problem/data/errors/";

/// The arm problem as YAML text; each pair of `edits` replaces the first
/// occurrence of its first text by its second.
inline std::string armProblem(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text = "robot: {urdf: " + kErrorData +
                     "arm.urdf}\n"
                     "world:\n  - {name: post, box: [0.2, 0.2, 1], pose: {xyz: [0, 1.5, 0]}}\n"
                     "start: {joints: {shoulder: 0, elbow: 0}}\n"
                     "goal: {joints: {shoulder: 1, elbow: 0.5}}\n";
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("no '" + from + "' in the arm problem");
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace qmp::test
