#include "qmp/robot/urdf.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "qmp/error.h"

namespace fs = std::filesystem;

namespace qmp::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// What the XML pass learns before urdfdom runs: the file order of the
/// joints (urdfdom keeps them in a name-sorted map) and early, precise
/// messages for the mistakes that urdfdom reports only to its log.
struct XmlFacts {
  std::map<std::string, int> jointOrder;
};

std::string attr(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v == nullptr ? std::string() : std::string(v);
}

std::string where(const std::string& source, const tinyxml2::XMLElement* e) {
  return source + " (line " + std::to_string(e->GetLineNum()) + ")";
}

/// The attributes of `e` that are given must be finite numbers (urdfdom
/// reads "nan" and "inf" as values, or rejects them without the joint).
void checkNumbers(const tinyxml2::XMLElement* e, const std::string& here,
                  const std::vector<const char*>& names) {
  if (e == nullptr) return;
  for (const char* name : names) {
    const char* text = e->Attribute(name);
    if (text == nullptr) continue;
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    while (end != nullptr && std::isspace(static_cast<unsigned char>(*end))) ++end;
    if (end == text || end == nullptr || *end != '\0' || !std::isfinite(value)) {
      throw InputError(here + ": <" + e->Name() + "> " + name + " '" + text +
                       "' is not a finite number");
    }
  }
}

/// One root link, and every link reached from it: a joint whose parent is
/// its own child, or a loop of joints, is rejected here, before urdfdom
/// (which builds the loop out of shared pointers and leaks it).
void checkTree(const tinyxml2::XMLElement* robot, const std::set<std::string>& links,
               const std::string& source) {
  std::map<std::string, std::pair<std::string, std::string>> parentOf;  // link -> (parent, joint)
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    parentOf[attr(j->FirstChildElement("child"), "link")] = {
        attr(j->FirstChildElement("parent"), "link"), attr(j, "name")};
  }
  std::vector<std::string> roots;
  for (const std::string& l : links) {
    if (parentOf.count(l) == 0) roots.push_back(l);
  }
  if (roots.size() > 1) {
    throw InputError(source + ": links '" + roots[0] + "' and '" + roots[1] +
                     "' both have no parent joint; a URDF must have one root link");
  }
  for (const std::string& l : links) {
    std::string at = l;
    for (std::size_t steps = 0; parentOf.count(at) != 0; ++steps) {
      if (steps >= links.size()) {
        throw InputError(source + ": joint '" + parentOf.at(l).second + "' of link '" + l +
                         "' is on a loop of joints; a URDF must be a tree");
      }
      at = parentOf.at(at).first;
    }
  }
}

XmlFacts checkXml(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(source + " (line " + std::to_string(doc.ErrorLineNum()) +
                     "): malformed XML: " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot") {
    throw InputError(source + ": the root element must be <robot>");
  }
  std::set<std::string> links;
  for (const auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const std::string name = attr(l, "name");
    if (name.empty()) throw InputError(where(source, l) + ": <link> has no name");
    if (!links.insert(name).second) {
      throw InputError(where(source, l) + ": link '" + name + "' is declared twice");
    }
  }
  if (links.empty()) throw InputError(source + ": the URDF has no <link>");
  std::set<std::string> children;
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const auto* c = j->FirstChildElement("child");
    const std::string child = c ? attr(c, "link") : std::string();
    if (!child.empty() && !children.insert(child).second) {
      throw InputError(where(source, j) + ": link '" + child + "' has a second parent joint '" +
                       attr(j, "name") + "'; a URDF must be a tree");
    }
  }
  static const std::set<std::string> kMovable{"revolute", "continuous", "prismatic"};
  XmlFacts facts;
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = attr(j, "name");
    const std::string type = attr(j, "type");
    if (name.empty()) throw InputError(where(source, j) + ": <joint> has no name");
    const std::string here = where(source, j) + ": joint '" + name + "'";
    if (type == "floating" || type == "planar") {
      throw InputError(here + " has type '" + type +
                       "'; a URDF may not contain floating or planar joints (the problem file "
                       "gives the base)");
    }
    if (kMovable.count(type) == 0 && type != "fixed") {
      throw InputError(here + " has unknown type '" + type + "'");
    }
    for (const char* end : {"parent", "child"}) {
      const auto* e = j->FirstChildElement(end);
      const std::string link = e ? attr(e, "link") : std::string();
      if (link.empty()) throw InputError(here + " has no <" + end + " link=...>");
      if (links.count(link) == 0) {
        throw InputError(here + ": " + end + " link '" + link + "' is not declared");
      }
    }
    if ((type == "revolute" || type == "prismatic") && !j->FirstChildElement("limit")) {
      throw InputError(here + " (" + type + ") has no <limit>");
    }
    checkNumbers(j->FirstChildElement("limit"), here, {"lower", "upper", "effort", "velocity"});
    if (!facts.jointOrder.emplace(name, static_cast<int>(facts.jointOrder.size())).second) {
      throw InputError(here + " is declared twice");
    }
  }
  checkTree(robot, links, source);
  return facts;
}

/// Keeps urdfdom's console_bridge log off the console while it parses and
/// remembers its first error, so that the reason becomes one line of an
/// InputError. Parses are serialised: the handler is process-wide.
class UrdfdomLog : public console_bridge::OutputHandler {
 public:
  UrdfdomLog() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~UrdfdomLog() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfdomLog(const UrdfdomLog&) = delete;
  UrdfdomLog& operator=(const UrdfdomLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && firstError_.empty()) {
      firstError_ = text.substr(0, text.find('\n'));
    }
  }
  const std::string& firstError() const { return firstError_; }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::string firstError_;
};

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  const Eigen::Quaterniond r(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  t.linear() = r.normalized().toRotationMatrix();
  return t;
}

class Builder {
 public:
  Builder(std::string source, std::string sourceDir, const PackagePath& packages)
      : source_(std::move(source)), sourceDir_(std::move(sourceDir)), packages_(packages) {}

  Model build(const urdf::ModelInterface& urdf, const XmlFacts& facts, BaseType base) {
    Model model;
    model.name = urdf.getName();
    model.sourcePath = source_;
    model.base = base;
    const urdf::LinkConstSharedPtr root = urdf.getRoot();
    if (!root) throw InputError(source_ + ": the URDF has no root link");

    // Depth-first, pre-order, children in file order, so that the dof order
    // is the one a reader of the file expects.
    std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack{{root, -1}};
    std::vector<std::string> mimicMaster;
    while (!stack.empty()) {
      auto [link, parentLink] = stack.back();
      stack.pop_back();
      const int index = static_cast<int>(model.links.size());
      model.links.push_back(convertLink(*link, model));
      if (parentLink >= 0) {
        model.links.back().parentJoint = static_cast<int>(model.joints.size());
        model.joints.push_back(convertJoint(*link->parent_joint, parentLink, index));
        mimicMaster.push_back(link->parent_joint->mimic ? link->parent_joint->mimic->joint_name
                                                        : std::string());
      }
      std::vector<urdf::JointSharedPtr> children = link->child_joints;
      for (const auto& joint : children) {
        // urdfdom reads XML with another parser, which can read a name
        // differently (a bare '&' in it, say) from qmp's check.
        if (facts.jointOrder.count(joint->name) == 0) {
          throw InputError(source_ + ": joint '" + joint->name +
                           "' is read differently by urdfdom and by qmp's XML check (a stray "
                           "'&' or '<' in a name?)");
        }
      }
      std::sort(children.begin(), children.end(), [&facts](const auto& a, const auto& b) {
        return facts.jointOrder.at(a->name) < facts.jointOrder.at(b->name);
      });
      for (auto it = children.rbegin(); it != children.rend(); ++it) {
        const urdf::LinkConstSharedPtr child = urdf.getLink((*it)->child_link_name);
        if (!child) {
          throw InputError(source_ + ": joint '" + (*it)->name + "' has an unknown child link");
        }
        stack.emplace_back(child, index);
      }
    }
    resolveMimics(model, mimicMaster);
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      Joint& joint = model.joints[j];
      if (joint.type != JointType::Fixed && joint.mimicOf < 0) {
        joint.dof = static_cast<int>(model.dofJoints.size());
        model.dofJoints.push_back(static_cast<int>(j));
      }
    }
    return model;
  }

 private:
  Link convertLink(const urdf::Link& in, Model& model) {
    Link out;
    out.name = in.name;
    std::vector<urdf::CollisionSharedPtr> collisions = in.collision_array;
    if (collisions.empty() && in.collision) collisions.push_back(in.collision);
    for (const auto& c : collisions) {
      if (!c || !c->geometry) continue;
      out.collision.push_back(convertGeometry(*c->geometry, c->origin, in.name, "collision"));
    }
    std::vector<urdf::VisualSharedPtr> visuals = in.visual_array;
    if (visuals.empty() && in.visual) visuals.push_back(in.visual);
    for (const auto& v : visuals) {
      if (!v || !v->geometry) continue;
      try {
        out.visual.push_back(convertGeometry(*v->geometry, v->origin, in.name, "visual"));
      } catch (const InputError& e) {
        model.warnings.push_back(std::string(e.what()) + " (visual element dropped)");
      }
    }
    return out;
  }

  Geometry convertGeometry(const urdf::Geometry& in, const urdf::Pose& origin,
                           const std::string& link, const char* role) {
    Geometry g;
    g.origin = toIsometry(origin);
    switch (in.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(in);
        g.kind = Geometry::Kind::Box;
        g.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(in);
        g.kind = Geometry::Kind::Sphere;
        g.size = Eigen::Vector3d(s.radius, 0.0, 0.0);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(in);
        g.kind = Geometry::Kind::Cylinder;
        g.size = Eigen::Vector3d(c.radius, c.length, 0.0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(in);
        g.kind = Geometry::Kind::Mesh;
        g.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
        const std::string here = source_ + ": link '" + link + "' " + role + " mesh";
        try {
          g.meshPath = packages_.resolve(m.filename, sourceDir_);
        } catch (const InputError& e) {
          throw InputError(here + ": " + e.what());
        }
        std::error_code ec;
        if (fs::is_directory(g.meshPath, ec)) {
          throw InputError(here + " '" + g.meshPath + "' is a directory (from '" + m.filename +
                           "')");
        }
        if (!fs::is_regular_file(g.meshPath, ec)) {
          throw InputError(here + " '" + g.meshPath + "' does not exist (from '" + m.filename +
                           "')");
        }
        break;
      }
    }
    return g;
  }

  Joint convertJoint(const urdf::Joint& in, int parentLink, int childLink) {
    Joint out;
    out.name = in.name;
    out.parentLink = parentLink;
    out.childLink = childLink;
    out.origin = toIsometry(in.parent_to_joint_origin_transform);
    const std::string here = source_ + ": joint '" + in.name + "'";
    switch (in.type) {
      case urdf::Joint::REVOLUTE:
        out.type = JointType::Revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        out.type = JointType::Continuous;
        break;
      case urdf::Joint::PRISMATIC:
        out.type = JointType::Prismatic;
        break;
      case urdf::Joint::FIXED:
        out.type = JointType::Fixed;
        return out;
      default:
        throw InputError(here + " has a type that qmp does not support");
    }
    const Eigen::Vector3d axis(in.axis.x, in.axis.y, in.axis.z);
    if (axis.norm() < 1e-12) throw InputError(here + " has a zero <axis>");
    out.axis = axis.normalized();
    if (out.type == JointType::Continuous) {
      out.lower = -kPi;
      out.upper = kPi;
    } else {
      if (!in.limits) throw InputError(here + " has no <limit>");
      out.lower = in.limits->lower;
      out.upper = in.limits->upper;
      if (!(out.lower <= out.upper)) {
        std::ostringstream msg;
        msg << here << ": <limit> lower " << out.lower << " is above upper " << out.upper;
        throw InputError(msg.str());
      }
    }
    if (in.mimic) {
      out.multiplier = in.mimic->multiplier;
      out.offset = in.mimic->offset;
    }
    return out;
  }

  /// Points every mimic at its ultimate dof master, composing the affine maps
  /// along the way, so that forward kinematics needs one lookup per joint.
  void resolveMimics(Model& model, const std::vector<std::string>& masterName) const {
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      if (masterName[j].empty()) continue;
      const int m = model.jointIndex(masterName[j]);
      if (m < 0) {
        throw InputError(source_ + ": joint '" + model.joints[j].name + "' mimics unknown joint '" +
                         masterName[j] + "'");
      }
      model.joints[j].mimicOf = m;
    }
    std::vector<Joint> resolved = model.joints;
    for (std::size_t j = 0; j < resolved.size(); ++j) {
      Joint& joint = resolved[j];
      if (joint.mimicOf < 0) continue;
      if (joint.type == JointType::Fixed) {
        throw InputError(source_ + ": fixed joint '" + joint.name + "' cannot mimic another joint");
      }
      double multiplier = joint.multiplier, offset = joint.offset;
      int master = joint.mimicOf;
      for (std::size_t steps = 0; model.joints[master].mimicOf >= 0; ++steps) {
        if (steps > model.joints.size()) {
          throw InputError(source_ + ": the mimic joints of '" + joint.name + "' form a cycle");
        }
        const Joint& next = model.joints[master];
        offset += multiplier * next.offset;
        multiplier *= next.multiplier;
        master = next.mimicOf;
      }
      if (model.joints[master].type == JointType::Fixed) {
        throw InputError(source_ + ": joint '" + joint.name + "' mimics fixed joint '" +
                         model.joints[master].name + "'");
      }
      joint.mimicOf = master;
      joint.multiplier = multiplier;
      joint.offset = offset;
    }
    model.joints = std::move(resolved);
  }

  std::string source_;
  std::string sourceDir_;
  const PackagePath& packages_;
};

}  // namespace

Model parseUrdfString(const std::string& xml, const std::string& sourceDir,
                      const PackagePath& packages, BaseType base, const std::string& sourceName) {
  const XmlFacts facts = checkXml(xml, sourceName);
  urdf::ModelInterfaceSharedPtr parsed;
  std::string why;
  {
    UrdfdomLog log;
    try {
      parsed = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (why.empty()) why = log.firstError();
  }
  if (!parsed) {
    throw InputError(sourceName + ": urdfdom rejected the URDF: " +
                     (why.empty() ? std::string("no reason given") : why));
  }
  return Builder(sourceName, sourceDir, packages).build(*parsed, facts, base);
}

Model loadUrdf(const std::string& path, const PackagePath& packages, BaseType base) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("URDF file '" + path + "' is a directory");
  if (!fs::is_regular_file(path, ec)) {
    throw InputError("URDF file '" + path + "' does not exist");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("URDF file '" + path + "' cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  const fs::path abs = fs::absolute(path, ec).lexically_normal();
  return parseUrdfString(text.str(), abs.parent_path().string(), packages, base, abs.string());
}

}  // namespace qmp::robot
