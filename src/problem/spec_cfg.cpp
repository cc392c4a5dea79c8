#include "qmp/problem/spec_cfg.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "qmp/error.h"
#include "qmp/problem/limits.h"
#include "qmp/problem/utf8.h"

namespace qmp::problem {
namespace {

namespace fs = std::filesystem;

struct Entry {
  std::string value;
  int line{0};
};

/// One [section] of the file, its keys in the order written.
struct Section {
  int line{0};
  std::vector<std::string> order;        ///< every key line, repeats included
  std::vector<Entry> orderEntries;       ///< the value of each line of `order`
  std::map<std::string, Entry> entries;  ///< the last value of each key
};

/// OMPL.app's benchmark files repeat planner keys ("aps=", "aps.name=...",
/// then "aps=" again): [planner] and [benchmark] may repeat a key.
bool repeatsAllowed(const std::string& section) {
  return section == "planner" || section == "benchmark";
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// A comment runs from a '#' or ';' at the start of a line or after a
/// space, so that a '#' inside a file name survives.
std::string stripComment(const std::string& line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    if ((line[i] == '#' || line[i] == ';') &&
        (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

class CfgReader {
 public:
  explicit CfgReader(std::string file) : file_(std::move(file)) {
    folder_ = fs::absolute(fs::path(file_)).parent_path();
  }

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(file_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                     message);
  }

  std::map<std::string, Section> parse() const {
    std::ifstream in(file_);
    std::error_code ec;
    if (fs::is_directory(file_, ec)) fail(0, "is a directory, not a problem file");
    if (!fs::is_regular_file(file_, ec) || !in) fail(0, "cannot open the problem file");
    std::map<std::string, Section> sections;
    Section* current = nullptr;
    std::string currentName;
    std::string text;
    for (int n = 1; std::getline(in, text); ++n) {
      const std::string line = trim(stripComment(text));
      if (line.empty()) continue;
      if (line.front() == '[') {
        if (line.back() != ']' || line.size() < 3)
          fail(n, "malformed section header '" + line + "'");
        const std::string name = lower(trim(line.substr(1, line.size() - 2)));
        auto [it, added] = sections.emplace(name, Section{});
        if (!added) fail(n, "section [" + name + "] appears twice");
        it->second.line = n;
        current = &it->second;
        currentName = name;
        continue;
      }
      const auto eq = line.find('=');
      if (eq == std::string::npos) fail(n, "expected key=value, got '" + line + "'");
      if (current == nullptr)
        fail(n, "key '" + trim(line.substr(0, eq)) + "' before any [section]");
      const std::string key = lower(trim(line.substr(0, eq)));
      if (key.empty()) fail(n, "a line with no key before '='");
      const Entry entry{trim(line.substr(eq + 1)), n};
      if (current->entries.count(key) != 0 && !repeatsAllowed(currentName)) {
        fail(n, "key '" + key + "' appears twice in its section");
      }
      current->entries[key] = entry;
      current->order.push_back(key);
      current->orderEntries.push_back(entry);
    }
    return sections;
  }

  const Entry& require(const Section& s, const std::string& section, const std::string& key) const {
    auto it = s.entries.find(key);
    if (it == s.entries.end()) fail(s.line, "[" + section + "] missing required key " + key);
    return it->second;
  }

  double number(const Entry& e, const std::string& section, const std::string& key) const {
    const char* begin = e.value.c_str();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(begin, &end);
    if (e.value.empty() || end != begin + e.value.size() || errno != 0 || !std::isfinite(value)) {
      fail(e.line, "[" + section + "] " + key + ": expected a number, got '" + e.value + "'");
    }
    return value;
  }

  double positive(const Entry& e, const std::string& section, const std::string& key) const {
    const double value = number(e, section, key);
    if (value <= 0.0) {
      fail(e.line, "[" + section + "] " + key + ": expected a positive number, got " + e.value);
    }
    return value;
  }

  std::string existingPath(const Entry& e, const std::string& key) const {
    if (e.value.empty()) fail(e.line, "[problem] " + key + ": expected a mesh file name");
    fs::path p(e.value);
    if (p.is_relative()) p = folder_ / p;
    p = p.lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      if (fs::is_directory(p, ec))
        fail(e.line, "[problem] " + key + ": is a directory: " + p.string());
      fail(e.line, "[problem] " + key + ": file not found: " + p.string());
    }
    return p.string();
  }

 private:
  std::string file_;
  fs::path folder_;
};

/// Keys of [problem] that qmp reads; any other is reported as ignored.
const std::set<std::string>& usedProblemKeys() {
  static const std::set<std::string> keys = [] {
    std::set<std::string> k{"robot", "world", "name"};
    for (const std::string s : {"start.", "goal."}) {
      for (const char* c : {"x", "y", "z", "axis.x", "axis.y", "axis.z", "theta"}) k.insert(s + c);
    }
    for (const char* c : {"volume.min.x", "volume.min.y", "volume.min.z", "volume.max.x",
                          "volume.max.y", "volume.max.z"}) {
      k.insert(c);
    }
    return k;
  }();
  return keys;
}

StateSpec readState(const CfgReader& r, const Section& s, const std::string& prefix, bool is2d) {
  auto get = [&](const std::string& key) {
    return r.number(r.require(s, "problem", prefix + key), "problem", prefix + key);
  };
  StateSpec state;
  state.hasBase = true;
  // One statement per key, so that a missing key is reported in file order.
  state.base.xyz.x() = get("x");
  state.base.xyz.y() = get("y");
  if (is2d) {
    state.base.rotation = Eigen::AngleAxisd(get("theta"), Eigen::Vector3d::UnitZ());
    return state;
  }
  state.base.xyz.z() = get("z");
  Eigen::Vector3d axis;
  axis.x() = get("axis.x");
  axis.y() = get("axis.y");
  axis.z() = get("axis.z");
  const double theta = get("theta");
  if (axis.norm() < 1e-12) {
    if (theta != 0.0) {
      r.fail(
          r.require(s, "problem", prefix + "axis.x").line,
          "[problem] " + prefix + "axis: a zero rotation axis with a non-zero " + prefix + "theta");
    }
    return state;
  }
  state.base.rotation = Eigen::AngleAxisd(theta, axis.normalized());
  return state;
}

/// OMPL.app's planner names, as qmp spells them.
const char* qmpPlannerName(std::string name) {
  if (name.rfind("geometric_", 0) == 0) name = name.substr(10);
  static const std::map<std::string, const char*> names{
      {"prm", "prm"},         {"lazyprm", "lazyprm"}, {"rrtconnect", "rrtconnect"},
      {"est", "est"},         {"kpiece", "kpiece"},   {"kpiece1", "kpiece"},
      {"qrrt", "qrrt"},       {"qmp", "qmp"},         {"prmstar", "prmstar"},
      {"rrtstar", "rrtstar"}, {"qmpstar", "qmpstar"}};
  auto it = names.find(name);
  return it == names.end() ? nullptr : it->second;
}

BenchmarkSpec readBenchmark(const CfgReader& r, const std::map<std::string, Section>& sections,
                            std::vector<std::string>& notices) {
  BenchmarkSpec b;
  if (auto it = sections.find("benchmark"); it != sections.end()) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < it->second.order.size(); ++i) {
      const std::string& key = it->second.order[i];
      const Entry& e = it->second.orderEntries[i];
      if (!seen.insert(key).second) {
        notices.push_back("key '" + key + "' repeated in [benchmark] (line " +
                          std::to_string(e.line) + "): the last value is used");
      }
      if (key == "time_limit") {
        b.timeLimit = r.positive(e, "benchmark", key);
        if (b.timeLimit > kMaxTimeLimit) r.fail(e.line, "[benchmark] time_limit: at most 1e7 s");
      } else if (key == "mem_limit") {
        b.memLimit = r.positive(e, "benchmark", key);
      } else if (key == "run_count") {
        const double count = r.positive(e, "benchmark", key);
        if (count != std::floor(count) || count > 1e9) {
          r.fail(e.line, "[benchmark] run_count: expected a positive whole number, got " + e.value);
        }
        b.runCount = static_cast<unsigned>(count);
      } else {
        notices.push_back("key '" + key + "' in [benchmark] ignored");
      }
    }
  }
  if (auto it = sections.find("planner"); it != sections.end()) {
    std::set<std::string> seen;
    for (const auto& key : it->second.order) {
      if (!seen.insert(key).second) {
        if (key.find('.') == std::string::npos && qmpPlannerName(key) != nullptr) {
          notices.push_back("planner '" + key + "' repeated in [planner]: run once");
        }
        continue;  // its first line already said what qmp does with it
      }
      const auto dot = key.find('.');
      if (dot != std::string::npos) {
        notices.push_back("planner parameter '" + key + "' in [planner] ignored");
        continue;
      }
      const char* name = qmpPlannerName(key);
      if (name == nullptr) {
        notices.push_back("unknown planner '" + key + "' in [planner] ignored");
      } else if (std::find(b.planners.begin(), b.planners.end(), name) == b.planners.end()) {
        b.planners.push_back(name);
      }
    }
  }
  return b;
}

}  // namespace

ProblemSpec loadProblemCfg(const std::string& path) {
  const CfgReader r(path);
  const auto sections = r.parse();
  auto problemIt = sections.find("problem");
  if (problemIt == sections.end()) r.fail(0, "missing section [problem]");
  const Section& p = problemIt->second;

  ProblemSpec spec;
  spec.sourcePath = path;
  spec.fromCfg = true;
  spec.name = replaceInvalidUtf8(fs::path(path).stem().string());
  if (auto it = p.entries.find("name"); it != p.entries.end() && !it->second.value.empty()) {
    if (!isValidUtf8(it->second.value)) r.fail(it->second.line, "[problem] name: not valid UTF-8");
    spec.name = it->second.value;
  }
  // OMPL.app writes z and the axis only for SE(3) problems.
  spec.is2d = true;
  for (const char* k : {"start.z", "start.axis.x", "start.axis.y", "start.axis.z"}) {
    if (p.entries.count(k) != 0) spec.is2d = false;
  }
  spec.robot.base = spec.is2d ? robot::BaseType::Planar : robot::BaseType::Floating;
  spec.robotMesh = r.existingPath(r.require(p, "problem", "robot"), "robot");
  if (auto it = p.entries.find("world"); it != p.entries.end()) {
    ShapeSpec world;
    world.kind = ShapeSpec::Kind::Mesh;
    world.meshPath = r.existingPath(it->second, "world");
    world.name = "world";
    spec.world.push_back(world);
  }
  spec.start = readState(r, p, "start.", spec.is2d);
  spec.goal = readState(r, p, "goal.", spec.is2d);

  const std::vector<std::string> axes =
      spec.is2d ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
  bool anyVolume = false;
  for (const auto& k : p.order) anyVolume = anyVolume || k.rfind("volume.", 0) == 0;
  if (anyVolume) {
    BoundsSpec bounds;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const std::string lo = "volume.min." + axes[i], hi = "volume.max." + axes[i];
      bounds.min[i] = r.number(r.require(p, "problem", lo), "problem", lo);
      bounds.max[i] = r.number(r.require(p, "problem", hi), "problem", hi);
      if (!(bounds.min[i] < bounds.max[i])) {
        r.fail(p.entries.at(hi).line, "[problem] " + hi + " must be above " + lo);
      }
    }
    spec.robot.bounds = bounds;
  }

  for (const auto& key : p.order) {
    const bool unused3d = spec.is2d && (key == "volume.min.z" || key == "volume.max.z" ||
                                        key.rfind("goal.axis.", 0) == 0 || key == "goal.z");
    if (usedProblemKeys().count(key) == 0 || unused3d) {
      spec.notices.push_back("key '" + key + "' in [problem] ignored");
    }
  }
  if (sections.count("benchmark") != 0 || sections.count("planner") != 0) {
    spec.benchmark = readBenchmark(r, sections, spec.notices);
  }
  for (const auto& [name, section] : sections) {
    if (name != "problem" && name != "benchmark" && name != "planner") {
      spec.notices.push_back("section [" + name + "] ignored");
    }
  }
  return spec;
}

}  // namespace qmp::problem
