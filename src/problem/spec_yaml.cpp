#include "qmp/problem/spec_yaml.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "qmp/error.h"
#include "qmp/problem/limits.h"
#include "qmp/problem/utf8.h"

namespace qmp::problem {
namespace {

namespace fs = std::filesystem;

using robot::BaseType;

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

std::string child(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

std::string indexed(const std::string& where, std::size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

/// A map whose keys have been checked against the known ones.
struct MapView {
  std::string where;  ///< field path, "" at the top level
  YAML::Node node;
  std::map<std::string, YAML::Node> entries;

  const YAML::Node* find(const std::string& key) const {
    auto it = entries.find(key);
    return it == entries.end() ? nullptr : &it->second;
  }
  bool has(const std::string& key) const { return entries.count(key) != 0; }
  std::string field(const std::string& key) const { return child(where, key); }
};

/// Turns every problem of the document into one InputError line that
/// names the file, the place in it and the field.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {
    folder_ = fs::absolute(fs::path(file_)).parent_path();
  }
  /// A document that is not a file: `source` names it, paths in it are
  /// relative to `folder`.
  /// Its lines and columns are not the user's, so messages name only the field.
  Reader(std::string source, const std::string& folder)
      : file_(std::move(source)), folder_(fs::absolute(fs::path(folder))), marks_(false) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(file_ + ": " + message);
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    if (marks_ && at.IsDefined()) {
      const YAML::Mark mark = at.Mark();
      if (mark.line >= 0) {
        throw InputError(file_ + ":" + std::to_string(mark.line + 1) + ":" +
                         std::to_string(mark.column + 1) + ": " + message);
      }
    }
    fail(message);
  }

  /// Null counts as an empty map, so that `planner:` alone means defaults.
  MapView openMap(const YAML::Node& node, const std::string& where,
                  const std::vector<std::string>& known) const {
    MapView view{where, node, {}};
    if (node.IsNull()) return view;
    const std::string place = where.empty() ? "the top level" : where;
    if (!node.IsMap()) fail(node, place + ": expected a map of keys (" + join(known) + ")");
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) fail(it->first, place + ": a key must be a plain word");
      const std::string key = it->first.Scalar();
      bool isKnown = false;
      for (const auto& k : known) isKnown = isKnown || k == key;
      if (!isKnown) {
        fail(it->first, "unknown key '" + key + "' " +
                            (where.empty() ? "at the top level" : "in " + where) +
                            " (known: " + join(known) + ")");
      }
      if (!view.entries.emplace(key, it->second).second) {
        fail(it->first, "duplicate key '" + key + "' in " + place);
      }
    }
    return view;
  }

  const YAML::Node& require(const MapView& map, const std::string& key) const {
    const YAML::Node* node = map.find(key);
    if (node == nullptr) {
      fail(map.node, "missing required field " + map.field(key));
    }
    return *node;
  }

  std::string describe(const YAML::Node& node) const {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a map";
    return "nothing";
  }

  double number(const YAML::Node& node, const std::string& field) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      fail(node, field + ": expected a number, got " + describe(node));
    }
    return value;
  }

  double positive(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (value <= 0.0) fail(node, field + ": expected a positive number, got " + node.Scalar());
    return value;
  }

  /// Seconds, at most kMaxTimeLimit.
  double timeLimit(const YAML::Node& node, const std::string& field) const {
    const double value = positive(node, field);
    if (value > kMaxTimeLimit) fail(node, field + ": at most 1e7 seconds, got " + node.Scalar());
    return value;
  }

  long long integer(const YAML::Node& node, const std::string& field) const {
    long long value = 0;
    if (!node.IsScalar() || !YAML::convert<long long>::decode(node, value)) {
      fail(node, field + ": expected a whole number, got " + describe(node));
    }
    return value;
  }

  bool boolean(const YAML::Node& node, const std::string& field) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
      fail(node, field + ": expected true or false, got " + describe(node));
    }
    return value;
  }

  /// Names and words end up in JSON, so they must be UTF-8; file paths
  /// (pathString) may hold any bytes the file system allows.
  std::string string(const YAML::Node& node, const std::string& field) const {
    const std::string text = pathString(node, field);
    if (!isValidUtf8(text)) fail(node, field + ": not valid UTF-8 text");
    return text;
  }

  std::string pathString(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || node.Scalar().empty()) {
      fail(node, field + ": expected a non-empty string, got " + describe(node));
    }
    return node.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& field,
                              const std::vector<std::size_t>& sizes) const {
    std::string allowed;
    bool sizeOk = false;
    for (auto s : sizes) {
      allowed += (allowed.empty() ? "" : " or ") + std::to_string(s);
      sizeOk = sizeOk || (node.IsSequence() && node.size() == s);
    }
    if (!sizeOk) fail(node, field + ": expected a list of " + allowed + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(number(node[i], indexed(field, i)));
    return out;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& field) const {
    const auto v = numbers(node, field, {3});
    return {v[0], v[1], v[2]};
  }

  /// Relative paths are relative to the problem file, so that a problem
  /// folder can be moved as a whole.
  std::string existingPath(const YAML::Node& node, const std::string& field,
                           bool directory = false) const {
    fs::path p(pathString(node, field));
    if (p.is_relative()) p = folder_ / p;
    p = p.lexically_normal();
    std::error_code ec;
    const bool ok = directory ? fs::is_directory(p, ec) : fs::is_regular_file(p, ec);
    if (!ok && !directory && fs::is_directory(p, ec)) {
      fail(node, field + ": is a directory, not a file: " + p.string());
    }
    if (!ok) {
      fail(node, field + ": " + (directory ? "folder" : "file") + " not found: " + p.string());
    }
    return p.string();
  }

 private:
  std::string file_;
  fs::path folder_;
  bool marks_{true};  ///< messages give the line and column
};

/// Indexed by robot::BaseType.
const char* const kBaseNames[] = {"fixed", "planar", "floating"};
static_assert(static_cast<int>(BaseType::Floating) == 2, "kBaseNames follows BaseType");

BoundsSpec readBounds(const Reader& r, const YAML::Node& node, BaseType base) {
  const MapView m = r.openMap(node, "robot.bounds", {"min", "max"});
  if (base == BaseType::Fixed) {
    r.fail(node, "robot.bounds: a fixed base has no bounds (set robot.base to planar or floating)");
  }
  BoundsSpec b;
  const std::vector<std::size_t> sizes =
      base == BaseType::Planar ? std::vector<std::size_t>{2, 3} : std::vector<std::size_t>{3};
  const auto lo = r.numbers(r.require(m, "min"), m.field("min"), sizes);
  const auto hi = r.numbers(r.require(m, "max"), m.field("max"), sizes);
  for (std::size_t i = 0; i < lo.size(); ++i) b.min[i] = lo[i];
  for (std::size_t i = 0; i < hi.size(); ++i) b.max[i] = hi[i];
  const int axes = base == BaseType::Planar ? 2 : 3;
  for (int i = 0; i < axes; ++i) {
    if (!(b.min[i] < b.max[i])) {
      r.fail(node, "robot.bounds: min must be below max on every axis (axis " +
                       std::string(1, "xyz"[i]) + ")");
    }
  }
  return b;
}

RobotSpec readRobot(const Reader& r, const YAML::Node& node) {
  const MapView m = r.openMap(node, "robot", {"urdf", "srdf", "base", "bounds", "package_path"});
  RobotSpec robot;
  if (const auto* n = m.find("package_path")) {
    if (n->IsScalar()) {
      robot.packagePath.push_back(r.existingPath(*n, m.field("package_path"), true));
    } else if (n->IsSequence()) {
      for (std::size_t i = 0; i < n->size(); ++i) {
        robot.packagePath.push_back(
            r.existingPath((*n)[i], indexed(m.field("package_path"), i), true));
      }
    } else {
      r.fail(*n, "robot.package_path: expected a folder or a list of folders");
    }
  }
  robot.urdf = r.existingPath(r.require(m, "urdf"), m.field("urdf"));
  if (const auto* n = m.find("srdf")) robot.srdf = r.existingPath(*n, m.field("srdf"));
  if (const auto* n = m.find("base")) {
    const std::string base = r.string(*n, m.field("base"));
    const auto* end = std::end(kBaseNames);
    const auto* found = std::find(std::begin(kBaseNames), end, base);
    if (found == end) {
      r.fail(*n, "robot.base: unknown base '" + base + "' (known: fixed, planar, floating)");
    }
    robot.base = static_cast<BaseType>(found - std::begin(kBaseNames));
  }
  if (const auto* n = m.find("bounds")) robot.bounds = readBounds(r, *n, robot.base);
  return robot;
}

PoseSpec readPose(const Reader& r, const YAML::Node& node, const std::string& where) {
  const MapView m = r.openMap(node, where, {"xyz", "rpy", "quaternion"});
  PoseSpec pose;
  if (const auto* n = m.find("xyz")) pose.xyz = r.vector3(*n, m.field("xyz"));
  const auto* rpy = m.find("rpy");
  const auto* quat = m.find("quaternion");
  if (rpy != nullptr && quat != nullptr) {
    r.fail(*quat, where + ": give either rpy or quaternion, not both");
  }
  if (rpy != nullptr) {
    const Eigen::Vector3d a = r.vector3(*rpy, m.field("rpy"));
    pose.rotation = rotationFromRpy(a.x(), a.y(), a.z());
  }
  if (quat != nullptr) {
    const auto q = r.numbers(*quat, m.field("quaternion"), {4});
    Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);  // the file says [x, y, z, w]
    if (rotation.norm() < 1e-9) r.fail(*quat, m.field("quaternion") + ": a zero quaternion");
    pose.rotation = rotation.normalized();
  }
  return pose;
}

StateSpec readState(const Reader& r, const YAML::Node& node, const std::string& where,
                    BaseType base) {
  if (!node.IsMap()) r.fail(node, where + ": expected a map of keys (base, joints)");
  const MapView m = r.openMap(node, where, {"base", "joints"});
  StateSpec state;
  const auto* b = m.find("base");
  if (base == BaseType::Fixed && b != nullptr) {
    r.fail(*b, m.field("base") + ": the robot's base is fixed (robot.base), so a state has none");
  }
  if (base != BaseType::Fixed) {
    if (b == nullptr) {
      r.fail(node, "missing required field " + m.field("base") + " (robot.base is " +
                       kBaseNames[static_cast<int>(base)] + ")");
    }
    state.hasBase = true;
    const std::string bw = m.field("base");
    if (base == BaseType::Planar) {
      const MapView bm = r.openMap(*b, bw, {"x", "y", "theta"});
      state.base.xyz.x() = r.number(r.require(bm, "x"), bm.field("x"));
      state.base.xyz.y() = r.number(r.require(bm, "y"), bm.field("y"));
      if (const auto* t = bm.find("theta")) {
        state.base.rotation =
            Eigen::AngleAxisd(r.number(*t, bm.field("theta")), Eigen::Vector3d::UnitZ());
      }
    } else {
      const MapView bm = r.openMap(*b, bw, {"xyz", "rpy", "quaternion"});
      r.require(bm, "xyz");
      state.base = readPose(r, *b, bw);
    }
  }
  if (const auto* j = m.find("joints")) {
    const std::string field = m.field("joints");
    if (!j->IsMap() && !j->IsNull()) r.fail(*j, field + ": expected a map joint_name: value");
    for (auto it = j->begin(); j->IsMap() && it != j->end(); ++it) {
      const std::string name = r.string(it->first, field);
      if (!state.joints.emplace(name, r.number(it->second, child(field, name))).second) {
        r.fail(it->first, "duplicate key '" + name + "' in " + field);
      }
    }
  }
  return state;
}

std::vector<SpaceFactor> parseSpace(const Reader& r, const YAML::Node& node,
                                    const std::string& field) {
  const std::string text = r.string(node, field);
  std::vector<SpaceFactor> factors;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('x', start), text.size());
    const std::string f = text.substr(start, end - start);
    static const std::map<std::string, SpaceFactor> kGroups{{"SO2", {SpaceFactor::Kind::SO2, 1}},
                                                            {"SO3", {SpaceFactor::Kind::SO3, 3}},
                                                            {"SE2", {SpaceFactor::Kind::SE2, 3}},
                                                            {"SE3", {SpaceFactor::Kind::SE3, 6}}};
    SpaceFactor factor;
    if (auto it = kGroups.find(f); it != kGroups.end()) {
      factor = it->second;
    } else if (f.size() >= 2 && f.size() <= 4 && f[0] == 'R' &&
               f.find_first_not_of("0123456789", 1) == std::string::npos && f[1] != '0') {
      factor = {SpaceFactor::Kind::R, std::stoi(f.substr(1))};
    } else {
      r.fail(node, field + ": cannot read space '" + text +
                       "' (write factors R<n>, SO2, SO3, SE2, SE3 joined by 'x', e.g. SE3xR4)");
    }
    factors.push_back(factor);
    start = end + 1;
  }
  return factors;
}

LevelSpec readSphere(const Reader& r, const YAML::Node& node, const std::string& where, bool disk) {
  LevelSpec level;
  level.kind = LevelSpec::Kind::Sphere;
  level.disk = disk;
  if (node.IsScalar()) {
    level.radius = r.positive(node, child(where, "radius"));
    return level;
  }
  const MapView m = r.openMap(node, where, {"radius", "link", "offset"});
  if (const auto* n = m.find("radius")) level.radius = r.positive(*n, m.field("radius"));
  if (const auto* n = m.find("link")) level.link = r.string(*n, m.field("link"));
  if (const auto* n = m.find("offset")) level.offset = r.vector3(*n, m.field("offset"));
  return level;
}

LevelSpec readLevel(const Reader& r, const YAML::Node& node, const std::string& where) {
  if (node.IsScalar()) {
    const std::string word = node.Scalar();
    if (word == "sphere" || word == "disk")
      return readSphere(r, YAML::Node(), where, word == "disk");
    if (word == "full") return LevelSpec{};
    r.fail(node, where + ": unknown level '" + word +
                     "' (write sphere, disk, full, or a map with one of urdf, joints, sphere, "
                     "disk, full)");
  }
  const MapView m = r.openMap(
      node, where, {"urdf", "space", "joints", "sphere", "disk", "full", "name", "delta"});
  std::vector<std::string> kinds;
  for (const char* k : {"urdf", "joints", "sphere", "disk", "full"}) {
    if (m.has(k)) kinds.push_back(k);
  }
  if (kinds.size() != 1) {
    r.fail(node, where + ": a level needs exactly one of urdf, joints, sphere, disk, full" +
                     (kinds.empty() ? std::string() : " (got " + join(kinds) + ")"));
  }
  const std::string& kind = kinds.front();
  if (m.has("space") && kind != "urdf") {
    r.fail(*m.find("space"), m.field("space") + ": only a urdf level declares its space");
  }
  LevelSpec level;
  if (kind == "urdf") {
    level.kind = LevelSpec::Kind::Urdf;
    level.urdf = r.existingPath(*m.find("urdf"), m.field("urdf"));
    const YAML::Node& space = r.require(m, "space");
    level.space = r.string(space, m.field("space"));
    level.spaceFactors = parseSpace(r, space, m.field("space"));
  } else if (kind == "joints") {
    level.kind = LevelSpec::Kind::Subset;
    const YAML::Node& j = *m.find("joints");
    const std::string field = m.field("joints");
    if (j.IsScalar()) {
      const long long n = r.integer(j, field);
      if (n < 0) r.fail(j, field + ": expected a number of joints >= 0, got " + j.Scalar());
      level.firstJoints = static_cast<int>(std::min<long long>(n, 1 << 20));
    } else if (j.IsSequence() && j.size() > 0) {
      std::set<std::string> seen;
      for (std::size_t i = 0; i < j.size(); ++i) {
        const std::string name = r.string(j[i], indexed(field, i));
        if (!seen.insert(name).second) r.fail(j[i], field + ": joint '" + name + "' listed twice");
        level.joints.push_back(name);
      }
    } else {
      r.fail(j, field + ": expected a number of joints or a non-empty list of joint names");
    }
  } else if (kind == "sphere" || kind == "disk") {
    level = readSphere(r, *m.find(kind), m.field(kind), kind == "disk");
  } else {
    if (!r.boolean(*m.find("full"), m.field("full"))) {
      r.fail(*m.find("full"), m.field("full") + ": write 'full: true' or leave the level out");
    }
  }
  if (const auto* n = m.find("name")) level.name = r.string(*n, m.field("name"));
  if (const auto* n = m.find("delta")) level.delta = r.positive(*n, m.field("delta"));
  return level;
}

void readLevels(const Reader& r, const YAML::Node& node, ProblemSpec& spec) {
  if (node.IsNull()) return;
  if (node.IsScalar()) {
    if (node.Scalar() != "auto") {
      r.fail(node, "levels: expected 'auto' or a list of levels, got '" + node.Scalar() + "'");
    }
    return;
  }
  if (!node.IsSequence() || node.size() == 0) {
    r.fail(node, "levels: expected 'auto' or a non-empty list of levels");
  }
  spec.autoLevels = false;
  const BaseType base = spec.robot.base;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string where = indexed("levels", i);
    LevelSpec level = readLevel(r, node[i], where);
    if (level.kind == LevelSpec::Kind::Full && i + 1 != node.size()) {
      r.fail(node[i], where + ": the full robot must be the last level");
    }
    if (level.kind == LevelSpec::Kind::Sphere && !level.disk && base != BaseType::Floating) {
      r.fail(node[i], where + ": a sphere level needs robot.base floating (use disk for planar)");
    }
    if (level.kind == LevelSpec::Kind::Sphere && level.disk && base != BaseType::Planar) {
      r.fail(node[i], where + ": a disk level needs robot.base planar (use sphere for floating)");
    }
    spec.levels.push_back(std::move(level));
  }
  // The finest level is the robot itself, whether or not the file says so.
  if (spec.levels.back().kind != LevelSpec::Kind::Full) spec.levels.emplace_back();
}

ShapeSpec readShape(const Reader& r, const YAML::Node& node, const std::string& where) {
  const MapView m =
      r.openMap(node, where, {"box", "sphere", "cylinder", "mesh", "scale", "pose", "name"});
  if (!node.IsMap())
    r.fail(node, where + ": expected a map with one of box, sphere, cylinder, mesh");
  std::vector<std::string> kinds;
  for (const char* k : {"box", "sphere", "cylinder", "mesh"}) {
    if (m.has(k)) kinds.push_back(k);
  }
  if (kinds.size() != 1) {
    r.fail(node, where + ": a shape needs exactly one of box, sphere, cylinder, mesh" +
                     (kinds.empty() ? std::string() : " (got " + join(kinds) + ")"));
  }
  const std::string& kind = kinds.front();
  const YAML::Node& value = *m.find(kind);
  const std::string field = m.field(kind);
  ShapeSpec shape;
  if (kind == "box") {
    shape.kind = ShapeSpec::Kind::Box;
    shape.size = r.vector3(value, field);
    if ((shape.size.array() <= 0.0).any()) r.fail(value, field + ": sides must be positive");
  } else if (kind == "sphere") {
    shape.kind = ShapeSpec::Kind::Sphere;
    shape.size = {r.positive(value, field), 0.0, 0.0};
  } else if (kind == "cylinder") {
    shape.kind = ShapeSpec::Kind::Cylinder;
    const auto v = r.numbers(value, field, {2});
    if (v[0] <= 0.0 || v[1] <= 0.0) r.fail(value, field + ": radius and length must be positive");
    shape.size = {v[0], v[1], 0.0};
  } else {
    shape.kind = ShapeSpec::Kind::Mesh;
    shape.meshPath = r.existingPath(value, field);
  }
  if (const auto* n = m.find("scale")) {
    if (shape.kind != ShapeSpec::Kind::Mesh) {
      r.fail(*n, m.field("scale") + ": only a mesh has a scale");
    }
    if (n->IsScalar()) {
      shape.scale = Eigen::Vector3d::Constant(r.positive(*n, m.field("scale")));
    } else {
      shape.scale = r.vector3(*n, m.field("scale"));
      if ((shape.scale.array() <= 0.0).any()) r.fail(*n, m.field("scale") + ": must be positive");
    }
  }
  if (const auto* n = m.find("pose")) shape.pose = readPose(r, *n, m.field("pose"));
  if (const auto* n = m.find("name")) shape.name = r.string(*n, m.field("name"));
  return shape;
}

PlannerSpec readPlanner(const Reader& r, const YAML::Node& node) {
  const MapView m =
      r.openMap(node, "planner", {"name", "time_limit", "seed", "motion_resolution", "parameters"});
  PlannerSpec planner;
  if (const auto* n = m.find("name")) planner.name = r.string(*n, m.field("name"));
  if (const auto* n = m.find("time_limit"))
    planner.timeLimit = r.timeLimit(*n, m.field("time_limit"));
  if (const auto* n = m.find("seed")) {
    std::uint64_t seed = 0;
    if (!n->IsScalar() || !YAML::convert<std::uint64_t>::decode(*n, seed) || seed > kMaxSeed) {
      r.fail(*n, m.field("seed") + ": expected a whole number from 0 to " +
                     std::to_string(kMaxSeed) + ", got " + r.describe(*n));
    }
    planner.seed = seed;
  }
  if (const auto* n = m.find("motion_resolution")) {
    planner.motionResolution = r.positive(*n, m.field("motion_resolution"));
  }
  if (const auto* n = m.find("parameters")) {
    if (!n->IsMap() && !n->IsNull()) {
      r.fail(*n, m.field("parameters") + ": expected a map name: value");
    }
    for (auto it = n->begin(); n->IsMap() && it != n->end(); ++it) {
      const std::string key = r.string(it->first, m.field("parameters"));
      if (!it->second.IsScalar()) {
        r.fail(it->second, child(m.field("parameters"), key) + ": expected a single value");
      }
      if (!planner.parameters.emplace(key, it->second.Scalar()).second) {
        r.fail(it->first, "duplicate key '" + key + "' in planner.parameters");
      }
    }
  }
  return planner;
}

BenchmarkSpec readBenchmark(const Reader& r, const YAML::Node& node) {
  const MapView m =
      r.openMap(node, "benchmark", {"time_limit", "mem_limit", "run_count", "planners"});
  BenchmarkSpec b;
  if (const auto* n = m.find("time_limit")) b.timeLimit = r.timeLimit(*n, m.field("time_limit"));
  if (const auto* n = m.find("mem_limit")) b.memLimit = r.positive(*n, m.field("mem_limit"));
  if (const auto* n = m.find("run_count")) {
    const long long count = r.integer(*n, m.field("run_count"));
    if (count <= 0 || count > std::numeric_limits<unsigned>::max()) {
      r.fail(*n, m.field("run_count") + ": expected a positive whole number");
    }
    b.runCount = static_cast<unsigned>(count);
  }
  if (const auto* n = m.find("planners")) {
    if (!n->IsSequence()) r.fail(*n, m.field("planners") + ": expected a list of planner names");
    for (std::size_t i = 0; i < n->size(); ++i) {
      b.planners.push_back(r.string((*n)[i], indexed(m.field("planners"), i)));
    }
  }
  return b;
}

/// The sections of a problem document; the name is left empty unless given.
ProblemSpec readDocument(const Reader& r, const YAML::Node& root) {
  if (root.IsNull()) r.fail("the problem file is empty");

  const MapView top = r.openMap(
      root, "",
      {"name", "robot", "levels", "world", "world_urdf", "start", "goal", "planner", "benchmark"});
  if (!root.IsMap()) r.fail(root, "expected a map of sections at the top level");

  ProblemSpec spec;
  if (const auto* n = top.find("name")) spec.name = r.string(*n, "name");
  // The robot comes first: the base type decides how levels and states read.
  spec.robot = readRobot(r, r.require(top, "robot"));
  if (const auto* n = top.find("levels")) readLevels(r, *n, spec);
  if (const auto* n = top.find("world")) {
    if (!n->IsSequence() && !n->IsNull()) r.fail(*n, "world: expected a list of shapes");
    for (std::size_t i = 0; n->IsSequence() && i < n->size(); ++i) {
      spec.world.push_back(readShape(r, (*n)[i], indexed("world", i)));
    }
  }
  if (const auto* n = top.find("world_urdf")) spec.worldUrdf = r.existingPath(*n, "world_urdf");
  spec.start = readState(r, r.require(top, "start"), "start", spec.robot.base);
  spec.goal = readState(r, r.require(top, "goal"), "goal", spec.robot.base);
  if (const auto* n = top.find("planner")) spec.planner = readPlanner(r, *n);
  if (const auto* n = top.find("benchmark")) spec.benchmark = readBenchmark(r, *n);
  return spec;
}

}  // namespace

ProblemSpec loadProblemYaml(const std::string& path) {
  const Reader r(path);
  std::error_code ec;
  if (fs::is_directory(path, ec)) r.fail("is a directory, not a problem file");
  if (!fs::is_regular_file(path, ec)) r.fail("cannot open the problem file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    r.fail(std::string("cannot read the problem file: ") + e.what());
  }
  ProblemSpec spec = readDocument(r, root);
  spec.sourcePath = path;
  if (spec.name.empty()) spec.name = replaceInvalidUtf8(fs::path(path).stem().string());
  return spec;
}

ProblemSpec readProblemYaml(const std::string& text, const std::string& source,
                            const std::string& folder) {
  const Reader r(source, folder);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    r.fail(std::string("malformed YAML: ") + e.msg);
  }
  ProblemSpec spec = readDocument(r, root);
  spec.sourcePath = source;
  if (spec.name.empty()) spec.name = source;
  return spec;
}

}  // namespace qmp::problem
