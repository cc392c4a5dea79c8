#include "qmp/problem/builtin.h"

#include <cctype>
#include <cmath>
#include <sstream>

#include "builtin_detail.h"
#include "qmp/error.h"

namespace qmp::problem {

namespace {

constexpr const char* kPrefix = "builtin:";
constexpr const char* kHypercubePrefix = "builtin:hypercube-";
constexpr const char* kStepInfix = "-step-";
constexpr int kHypercubeMin = 3;
constexpr int kHypercubeMax = 300;

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool allDigits(const std::string& s) {
  bool numeric = !s.empty() && s.size() <= 4;
  for (char c : s) numeric = numeric && std::isdigit(static_cast<unsigned char>(c)) != 0;
  return numeric;
}

/// "builtin:hypercube-N" or "builtin:hypercube-N-step-S".
detail::HypercubeSpec parseHypercube(const std::string& name) {
  std::string rest = name.substr(std::string(kHypercubePrefix).size());
  std::string stepText;
  const std::size_t at = rest.find(kStepInfix);
  if (at != std::string::npos) {
    stepText = rest.substr(at + std::string(kStepInfix).size());
    rest = rest.substr(0, at);
  }
  const int n = allDigits(rest) ? std::stoi(rest) : -1;
  if (n < kHypercubeMin || n > kHypercubeMax) {
    std::ostringstream msg;
    msg << "problem '" << name << "': the hypercube dimension N must be an integer in ["
        << kHypercubeMin << ", " << kHypercubeMax << "]";
    throw InputError(msg.str());
  }
  detail::HypercubeSpec spec;
  spec.dimension = n;
  if (at != std::string::npos) {
    const int largest = n - 2;  // R^2 < R^N
    spec.step = allDigits(stepText) ? std::stoi(stepText) : -1;
    if (spec.step < 1 || spec.step > largest) {
      std::ostringstream msg;
      msg << "problem '" << name << "': the level step S of builtin:hypercube-N-step-S must be "
          << "an integer in [1, " << largest << "] (N - 2)";
      throw InputError(msg.str());
    }
  }
  return spec;
}

}  // namespace

bool isBuiltinName(const std::string& name) { return startsWith(name, kPrefix); }

std::vector<std::string> builtinNames() {
  return {"builtin:hypercube-N", "builtin:planar-arm", "builtin:nonsimple", "builtin:spurious",
          "builtin:double-l"};
}

Problem makeBuiltin(const std::string& name, const BuiltinOptions& options) {
  if (!(options.delta > 0.0) || !std::isfinite(options.delta)) {
    std::ostringstream msg;
    msg << "problem '" << name << "': delta must be a positive number, got " << options.delta;
    throw InputError(msg.str());
  }
  if (startsWith(name, kHypercubePrefix))
    return detail::makeHypercube(parseHypercube(name), options);
  if (name == "builtin:planar-arm") return detail::makePlanarArm(options);
  if (name == "builtin:nonsimple") return detail::makeNonsimple(options);
  if (name == "builtin:spurious") return detail::makeSpurious(options);
  if (name == "builtin:double-l") return detail::makeDoubleL(options);
  std::string known;
  for (const auto& n : builtinNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("problem '" + name + "': unknown built-in problem (known: " + known + ")");
}

}  // namespace qmp::problem
