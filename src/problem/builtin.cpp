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
constexpr int kHypercubeMin = 3;
constexpr int kHypercubeMax = 300;

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

int parseHypercubeDimension(const std::string& name) {
  const std::string digits = name.substr(std::string(kHypercubePrefix).size());
  bool numeric = !digits.empty() && digits.size() <= 4;
  for (char c : digits) numeric = numeric && std::isdigit(static_cast<unsigned char>(c)) != 0;
  const int n = numeric ? std::stoi(digits) : -1;
  if (n < kHypercubeMin || n > kHypercubeMax) {
    std::ostringstream msg;
    msg << "problem '" << name << "': the hypercube dimension N must be an integer in ["
        << kHypercubeMin << ", " << kHypercubeMax << "]";
    throw InputError(msg.str());
  }
  return n;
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
    return detail::makeHypercube(parseHypercubeDimension(name), options);
  if (name == "builtin:planar-arm") return detail::makePlanarArm(options);
  if (name == "builtin:nonsimple") return detail::makeNonsimple(options);
  if (name == "builtin:spurious") return detail::makeSpurious(options);
  if (name == "builtin:double-l") return detail::makeDoubleL(options);
  std::string known;
  for (const auto& n : builtinNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("problem '" + name + "': unknown built-in problem (known: " + known + ")");
}

}  // namespace qmp::problem
