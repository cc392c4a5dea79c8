#include "qmp/view/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>

#include <ompl/base/ScopedState.h>

#include "qmp/collision/mesh.h"
#include "qmp/collision/world.h"
#include "qmp/error.h"
#include "qmp/robot/model.h"

namespace qmp::view {

namespace ob = ompl::base;
using json = nlohmann::json;
using robot::Geometry;

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const std::uint32_t v = (bytes[i] << 16) | (two ? bytes[i + 1] << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

/// The bytes of an unsigned integer, least significant first.
template <typename Unsigned>
void appendLittleEndian(std::vector<std::uint8_t>& out, Unsigned v) {
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i)
    out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

std::string base64Float32(const std::vector<float>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 4);
  for (float f : values) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    appendLittleEndian(bytes, bits);
  }
  return base64(bytes);
}

std::string base64Uint32(const std::vector<std::uint32_t>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 4);
  for (std::uint32_t v : values) appendLittleEndian(bytes, v);
  return base64(bytes);
}

std::string base64Uint16(const std::vector<std::uint16_t>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 2);
  for (std::uint16_t v : values) appendLittleEndian(bytes, v);
  return base64(bytes);
}

PageMesh pageMesh(const std::vector<Eigen::Vector3d>& vertices,
                  const std::vector<Eigen::Vector3i>& triangles) {
  // Vertices are merged by the bits of their Float32 coordinates (with -0
  // as +0), which orders every value, NaN included.
  using Key = std::array<std::uint32_t, 3>;
  const auto bits = [](float f) {
    if (f == 0.0f) f = 0.0f;
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
  };
  constexpr std::uint32_t kUnnumbered = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> number(vertices.size(), kUnnumbered);
  std::map<Key, std::uint32_t> byPosition;
  std::vector<Eigen::Vector3f> merged;
  PageMesh out;
  out.triangles = triangles.size();
  out.indices.reserve(triangles.size() * 3);
  for (const Eigen::Vector3i& t : triangles)
    for (int c = 0; c < 3; ++c) {
      const auto v = static_cast<std::size_t>(t[c]);
      if (number[v] == kUnnumbered) {
        const Eigen::Vector3f p = vertices[v].cast<float>();
        const auto [it, inserted] = byPosition.emplace(Key{bits(p.x()), bits(p.y()), bits(p.z())},
                                                       static_cast<std::uint32_t>(merged.size()));
        if (inserted) merged.push_back(p);
        number[v] = it->second;
      }
      out.indices.push_back(number[v]);
    }
  if (merged.empty()) return out;
  Eigen::Vector3f lo = merged.front(), hi = merged.front();
  for (const Eigen::Vector3f& p : merged) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  constexpr double kLevels = 65535.0;
  out.quantized.reserve(merged.size() * 3);
  for (int c = 0; c < 3; ++c) {
    out.min[c] = lo[c];
    out.step[c] = static_cast<float>((static_cast<double>(hi[c]) - lo[c]) / kLevels);
  }
  for (const Eigen::Vector3f& p : merged)
    for (int c = 0; c < 3; ++c) {
      const double q = out.step[c] > 0.0f ? (static_cast<double>(p[c]) - lo[c]) / out.step[c] : 0.0;
      out.quantized.push_back(static_cast<std::uint16_t>(std::clamp(std::lround(q), 0L, 65535L)));
    }
  return out;
}

namespace {

/// A pose as the page reads it: x, y, z, qx, qy, qz, qw.
void appendPose(std::vector<float>& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  for (double v : {pose.translation().x(), pose.translation().y(), pose.translation().z(), q.x(),
                   q.y(), q.z(), q.w()})
    out.push_back(static_cast<float>(v));
}

json poseJson(const Eigen::Isometry3d& pose) {
  std::vector<float> p;
  appendPose(p, pose);
  return json(p);
}

const char* kindName(Geometry::Kind kind) {
  switch (kind) {
    case Geometry::Kind::Box:
      return "box";
    case Geometry::Kind::Sphere:
      return "sphere";
    case Geometry::Kind::Cylinder:
      return "cylinder";
    case Geometry::Kind::Mesh:
      return "mesh";
  }
  return "box";
}

json sizeJson(const Eigen::Vector3d& size) { return {size.x(), size.y(), size.z()}; }

/// Each mesh once, however many links and obstacles use it.
class MeshTable {
 public:
  int add(const std::shared_ptr<const collision::TriangleMesh>& mesh) {
    const auto [it, inserted] = index_.emplace(mesh.get(), static_cast<int>(meshes_.size()));
    if (inserted) meshes_.push_back(mesh);
    return it->second;
  }

  /// Each mesh as pageMesh() makes it; indices as Uint16 where the mesh
  /// has few enough vertices (indexBytes 2), else as Uint32 (indexBytes 4).
  json toJson() const {
    json out = json::array();
    for (const auto& mesh : meshes_) {
      const PageMesh m = pageMesh(mesh->vertices, mesh->triangles);
      const std::size_t vertexCount = m.quantized.size() / 3;
      json entry = {{"vertices", vertexCount},
                    {"triangles", m.triangles},
                    {"min", m.min},
                    {"step", m.step},
                    {"positions", base64Uint16(m.quantized)}};
      if (vertexCount <= 65536) {
        entry["indexBytes"] = 2;
        const std::vector<std::uint16_t> small(m.indices.begin(), m.indices.end());
        entry["indices"] = base64Uint16(small);
      } else {
        entry["indexBytes"] = 4;
        entry["indices"] = base64Uint32(m.indices);
      }
      out.push_back(std::move(entry));
    }
    return out;
  }

 private:
  std::map<const collision::TriangleMesh*, int> index_;
  std::vector<std::shared_ptr<const collision::TriangleMesh>> meshes_;
};

/// One drawable geometry: its kind and size, or its mesh, in its own frame.
json shapeJson(Geometry::Kind kind, const Eigen::Vector3d& size, int mesh) {
  json s = {{"kind", kindName(kind)}};
  if (kind == Geometry::Kind::Mesh)
    s["mesh"] = mesh;
  else
    s["size"] = sizeJson(size);
  return s;
}

struct RobotParts {
  std::vector<int> drawnLinks;  ///< model link index of each drawn link
  json parts = json::array();
  bool anyVisual{false};
};

/// The parts of one geometry list, or nothing if a mesh of it cannot be
/// read (so that the caller falls back to the link's other list).
bool appendParts(const std::vector<Geometry>& geometries, int drawnIndex, const std::string& set,
                 collision::MeshCache& cache, MeshTable& meshes, json& parts,
                 std::vector<std::string>& warnings, const std::string& linkName) {
  json out = json::array();
  for (const Geometry& g : geometries) {
    int mesh = -1;
    if (g.kind == Geometry::Kind::Mesh) {
      try {
        mesh = meshes.add(cache.load(g.meshPath, g.scale));
      } catch (const InputError& e) {
        warnings.push_back("link '" + linkName + "': " + set + " " + e.what());
        return false;
      }
    }
    json part = shapeJson(g.kind, g.size, mesh);
    part["link"] = drawnIndex;
    part["origin"] = poseJson(g.origin);
    part["set"] = set;
    out.push_back(std::move(part));
  }
  for (json& p : out) parts.push_back(std::move(p));
  return true;
}

/// The robot as the issue asks: its visual geometry if it has any, and its
/// collision geometry otherwise. Links with collision geometry only (helper
/// links such as Baxter's collision cylinders) are then not drawn; a link
/// whose visual mesh cannot be read falls back to its collision geometry.
RobotParts robotParts(const robot::Model& model, MeshTable& meshes,
                      std::vector<std::string>& warnings) {
  collision::MeshCache cache;
  RobotParts robot;
  robot.anyVisual = std::any_of(model.links.begin(), model.links.end(),
                                [](const robot::Link& l) { return !l.visual.empty(); });
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const robot::Link& link = model.links[l];
    const std::vector<Geometry>& geometries = robot.anyVisual ? link.visual : link.collision;
    if (geometries.empty()) continue;
    const int drawn = static_cast<int>(robot.drawnLinks.size());
    bool ok = appendParts(geometries, drawn, robot.anyVisual ? "visual" : "collision", cache,
                          meshes, robot.parts, warnings, link.name);
    if (!ok && robot.anyVisual && !link.collision.empty()) {
      warnings.push_back("link '" + link.name + "': drawn with its collision geometry");
      ok = appendParts(link.collision, drawn, "collision", cache, meshes, robot.parts, warnings,
                       link.name);
    }
    if (ok) robot.drawnLinks.push_back(static_cast<int>(l));
  }
  return robot;
}

json worldObstacles(const collision::World& world, MeshTable& meshes) {
  json out = json::array();
  for (const collision::Obstacle& o : world.obstacles()) {
    const int mesh = o.shape.mesh ? meshes.add(o.shape.mesh) : -1;
    json obstacle = shapeJson(o.shape.kind, o.shape.size, mesh);
    obstacle["name"] = o.name;
    obstacle["pose"] = poseJson(o.pose);
    out.push_back(std::move(obstacle));
  }
  return out;
}

/// The numbers of a full-robot state at `field` of the result.
std::vector<double> stateAt(const json& value, const std::string& source, const std::string& field,
                            std::size_t dimension) {
  const auto bad = [&](const std::string& what) {
    return InputError(source + ": " + field + ": " + what);
  };
  if (!value.is_array()) throw bad("expected a list of numbers");
  if (value.size() != dimension)
    throw bad("expected " + std::to_string(dimension) +
              " numbers (the full robot's coordinates), " + "got " + std::to_string(value.size()));
  std::vector<double> reals;
  reals.reserve(dimension);
  for (const json& v : value) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) throw bad("expected finite numbers");
    reals.push_back(v.get<double>());
  }
  return reals;
}

/// Indices into a list of `count`, at `field`; `arity` > 1 reads pairs.
std::vector<std::uint32_t> indicesAt(const json& value, const std::string& source,
                                     const std::string& field, std::size_t count,
                                     std::size_t arity) {
  const auto bad = [&](const std::string& what) {
    return InputError(source + ": " + field + ": " + what);
  };
  std::vector<std::uint32_t> out;
  if (value.is_null()) return out;
  if (!value.is_array()) throw bad("expected a list");
  const auto index = [&](const json& v) {
    if (!v.is_number_integer() || v.get<long long>() < 0 ||
        static_cast<unsigned long long>(v.get<long long>()) >= count)
      throw bad("expected vertex indices below " + std::to_string(count) +
                ", the roadmap's number of vertices");
    return static_cast<std::uint32_t>(v.get<long long>());
  };
  for (const json& item : value) {
    if (arity == 1) {
      out.push_back(index(item));
      continue;
    }
    if (!item.is_array() || item.size() != arity)
      throw bad("expected pairs of vertex indices [i, j]");
    for (const json& v : item) out.push_back(index(v));
  }
  return out;
}

/// The path at frames spaced evenly in time, each segment given frames in
/// proportion to its length in the full robot's space, so that the robot
/// moves at a steady pace on the page.
std::vector<std::vector<double>> pathFrames(const problem::Problem& problem,
                                            std::vector<std::vector<double>> waypoints,
                                            const PageOptions& options) {
  const ob::SpaceInformationPtr& si = problem.full();
  const ob::StateSpacePtr& space = si->getStateSpace();
  ob::ScopedState<> a(space), b(space), c(space);
  // JSON rounds: a quaternion written with 6 digits is no longer of unit
  // length, which OMPL's SO(3) distance asserts.
  for (std::vector<double>& w : waypoints) {
    a = w;
    space->enforceBounds(a.get());
    space->copyToReals(w, a.get());
  }
  if (waypoints.size() < 2) return waypoints;
  const std::size_t segments = waypoints.size() - 1;
  std::vector<double> lengths(segments);
  double total = 0.0;
  for (std::size_t i = 0; i < segments; ++i) {
    a = waypoints[i];
    b = waypoints[i + 1];
    lengths[i] = si->distance(a.get(), b.get());
    total += lengths[i];
  }
  const double budget =
      static_cast<double>(std::min(options.maxFrames, options.framesPerSegment * segments));
  std::vector<std::vector<double>> frames{waypoints.front()};
  std::vector<double> reals;
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t steps =
        total > 0.0 ? std::max<std::size_t>(1, std::lround(budget * lengths[i] / total)) : 1;
    a = waypoints[i];
    b = waypoints[i + 1];
    for (std::size_t s = 1; s < steps; ++s) {
      space->interpolate(a.get(), b.get(), static_cast<double>(s) / steps, c.get());
      space->copyToReals(reals, c.get());
      frames.push_back(reals);
    }
    frames.push_back(waypoints[i + 1]);
  }
  return frames;
}

json levelJson(const problem::Problem& problem, const json& level, std::size_t k,
               std::size_t levelCount, const std::string& source) {
  const problem::Scene& scene = *problem.scene;
  // A planner that is not QMP reports one level, the full robot's: its
  // roadmap is drawn through the full robot's link.
  int link = 0;
  if (!scene.levelLink.empty())
    link = levelCount == scene.levelLink.size() ? scene.levelLink[k] : scene.levelLink.back();
  json out = {{"name", level.value("name", "level " + std::to_string(k + 1))},
              {"vertices", level.contains("vertices") ? level["vertices"] : json(nullptr)},
              {"edges", level.contains("edges") ? level["edges"] : json(nullptr)},
              {"link", scene.model->links.at(link).name}};
  if (!level.contains("roadmap") || level["roadmap"].is_null()) return out;

  const std::string field = "levels[" + std::to_string(k) + "].roadmap";
  const json& roadmap = level["roadmap"];
  if (!roadmap.is_object() || !roadmap.contains("vertices") || !roadmap["vertices"].is_array())
    throw InputError(source + ": " + field + ": expected {vertices, edges, path}");
  const json& vertices = roadmap["vertices"];
  std::vector<float> points;
  points.reserve(vertices.size() * 3);
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    scene.linkPoses(stateAt(vertices[i], source, field + ".vertices[" + std::to_string(i) + "]",
                            problem.start.size()),
                    poses);
    const Eigen::Vector3d p = poses.at(link).translation();
    for (int c = 0; c < 3; ++c) points.push_back(static_cast<float>(p[c]));
  }
  const std::vector<std::uint32_t> edges =
      indicesAt(roadmap.value("edges", json()), source, field + ".edges", vertices.size(), 2);
  const std::vector<std::uint32_t> path =
      indicesAt(roadmap.value("path", json()), source, field + ".path", vertices.size(), 1);
  out["roadmap"] = {{"count", vertices.size()},      {"points", base64Float32(points)},
                    {"edgeCount", edges.size() / 2}, {"edges", base64Uint32(edges)},
                    {"pathCount", path.size()},      {"path", base64Uint32(path)}};
  return out;
}

json infoJson(const problem::Problem& problem, const json& result) {
  json info = json::object();
  for (const char* key : {"planner", "status", "time", "length", "reason", "certified", "seed"})
    if (result.contains(key)) info[key] = result[key];
  info["problem"] = problem.name;
  return info;
}

}  // namespace

json pageData(const problem::Problem& problem, const json& result, const std::string& source,
              std::vector<std::string>& warnings, const PageOptions& options) {
  if (!problem.scene || !problem.scene->model || !problem.scene->linkPoses)
    throw InputError(source + ": problem '" + problem.name +
                     "' is a built-in problem, which has no robot or world to draw; "
                     "plan a problem file to view it");
  if (!result.is_object()) throw InputError(source + ": expected a JSON object");
  const problem::Scene& scene = *problem.scene;
  const std::size_t dimension = problem.start.size();

  MeshTable meshes;
  const RobotParts robot = robotParts(*scene.model, meshes, warnings);
  json world = scene.world ? worldObstacles(*scene.world, meshes) : json::array();

  std::vector<std::vector<double>> waypoints;
  if (result.contains("waypoints") && !result["waypoints"].is_null()) {
    if (!result["waypoints"].is_array())
      throw InputError(source + ": waypoints: expected a list of states");
    for (std::size_t i = 0; i < result["waypoints"].size(); ++i)
      waypoints.push_back(stateAt(result["waypoints"][i], source,
                                  "waypoints[" + std::to_string(i) + "]", dimension));
  }
  const std::vector<std::vector<double>> frames =
      waypoints.empty() ? std::vector<std::vector<double>>{problem.start}
                        : pathFrames(problem, waypoints, options);

  const int traceLink = scene.levelLink.empty() ? 0 : scene.levelLink.back();
  std::vector<Eigen::Isometry3d> poses;
  std::vector<float> framePoses, trace;
  framePoses.reserve(frames.size() * robot.drawnLinks.size() * 7);
  for (const std::vector<double>& f : frames) {
    scene.linkPoses(f, poses);
    for (int l : robot.drawnLinks) appendPose(framePoses, poses.at(l));
    const Eigen::Vector3d p = poses.at(traceLink).translation();
    for (int c = 0; c < 3; ++c) trace.push_back(static_cast<float>(p[c]));
  }
  const auto ghost = [&](const std::vector<double>& state) {
    std::vector<float> out;
    scene.linkPoses(state, poses);
    for (int l : robot.drawnLinks) appendPose(out, poses.at(l));
    return base64Float32(out);
  };

  json links = json::array();
  for (int l : robot.drawnLinks) links.push_back(scene.model->links[l].name);
  json levels = json::array();
  if (result.contains("levels") && result["levels"].is_array()) {
    const json& in = result["levels"];
    for (std::size_t k = 0; k < in.size(); ++k) {
      if (!in[k].is_object())
        throw InputError(source + ": levels[" + std::to_string(k) + "]: expected an object");
      levels.push_back(levelJson(problem, in[k], k, in.size(), source));
    }
  }

  return {{"info", infoJson(problem, result)},
          {"robot",
           {{"name", scene.model->name},
            {"links", links},
            {"parts", robot.parts},
            {"visual", robot.anyVisual}}},
          {"world", world},
          {"meshes", meshes.toJson()},
          {"frames",
           {{"count", frames.size()},
            {"waypoints", std::max<std::size_t>(1, waypoints.size())},
            {"poses", base64Float32(framePoses)},
            {"trace", base64Float32(trace)},
            {"traceLink", scene.model->links.at(traceLink).name}}},
          {"start", ghost(problem.start)},
          {"goal", ghost(problem.goal)},
          {"levels", levels}};
}

}  // namespace qmp::view
