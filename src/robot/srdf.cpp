#include "qmp/robot/srdf.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <tinyxml2.h>

#include "qmp/error.h"
#include "qmp/robot/subset.h"

namespace fs = std::filesystem;

namespace qmp::robot {
namespace {

class Reader {
 public:
  Reader(const std::string& source, const Model& model) : source_(source), model_(model) {}

  Srdf read(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
      throw InputError(source_ + " (line " + std::to_string(doc.ErrorLineNum()) +
                       "): malformed XML: " + doc.ErrorStr());
    }
    const tinyxml2::XMLElement* robot = doc.RootElement();
    if (robot == nullptr || std::string(robot->Name()) != "robot") {
      throw InputError(source_ + ": the root element must be <robot>");
    }
    Srdf srdf;
    srdf.sourcePath = source_;
    const char* robotName = robot->Attribute("name");
    if (robotName != nullptr && !model_.name.empty() && model_.name != robotName) {
      throw InputError(source_ + ": <robot name> is '" + robotName +
                       "', but the URDF's robot is '" + model_.name +
                       "': the SRDF is for another robot");
    }
    for (const auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "disable_collisions") {
        const std::string a = link(e, "link1"), b = link(e, "link2");
        srdf.disabledCollisions.emplace_back(a, b);
      } else if (tag == "group") {
        srdf.groups.push_back(readGroup(e));
      }
    }
    std::set<std::string> names;
    for (const Srdf::Group& g : srdf.groups) {
      if (!names.insert(g.name).second) {
        throw InputError(source_ + ": group '" + g.name + "' is defined twice");
      }
    }
    for (const Srdf::Group& g : srdf.groups) {
      for (const std::string& sub : g.subgroups) {
        if (names.count(sub) == 0) {
          throw InputError(source_ + ": group '" + g.name + "' includes unknown group '" + sub +
                           "'");
        }
      }
    }
    return srdf;
  }

 private:
  std::string where(const tinyxml2::XMLElement* e) const {
    return source_ + " (line " + std::to_string(e->GetLineNum()) + ")";
  }

  std::string required(const tinyxml2::XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (v == nullptr || *v == '\0') {
      throw InputError(where(e) + ": <" + e->Name() + "> has no '" + attr + "' attribute");
    }
    return v;
  }

  std::string link(const tinyxml2::XMLElement* e, const char* attr) const {
    const std::string name = required(e, attr);
    if (model_.linkIndex(name) < 0) {
      throw InputError(where(e) + ": <" + e->Name() + "> names link '" + name +
                       "', which the URDF does not have");
    }
    return name;
  }

  std::string joint(const tinyxml2::XMLElement* e) const {
    const std::string name = required(e, "name");
    if (model_.jointIndex(name) < 0) {
      throw InputError(where(e) + ": <joint> names joint '" + name +
                       "', which the URDF does not have");
    }
    return name;
  }

  Srdf::Group readGroup(const tinyxml2::XMLElement* g) const {
    Srdf::Group group;
    group.name = required(g, "name");
    for (const auto* e = g->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "joint") {
        group.joints.push_back(joint(e));
      } else if (tag == "link") {
        group.links.push_back(link(e, "name"));
      } else if (tag == "chain") {
        group.chains.push_back({link(e, "base_link"), link(e, "tip_link")});
      } else if (tag == "group") {
        group.subgroups.push_back(required(e, "name"));
      }
    }
    return group;
  }

  std::string source_;
  const Model& model_;
};

void collectDofs(const Srdf& srdf, const Model& model, const Srdf::Group& group,
                 std::set<std::string>& visited, std::set<int>& dofs) {
  if (!visited.insert(group.name).second) return;
  auto addJoint = [&](int j) {
    if (j >= 0 && model.joints[static_cast<std::size_t>(j)].dof >= 0) {
      dofs.insert(model.joints[static_cast<std::size_t>(j)].dof);
    }
  };
  for (const std::string& j : group.joints) addJoint(model.jointIndex(j));
  for (const std::string& l : group.links) {
    const int i = model.linkIndex(l);
    if (i >= 0) addJoint(model.links[static_cast<std::size_t>(i)].parentJoint);
  }
  for (const Srdf::Chain& c : group.chains) {
    for (const int j : jointsOfChain(model, c.baseLink, c.tipLink)) addJoint(j);
  }
  for (const std::string& sub : group.subgroups) {
    if (const Srdf::Group* g = srdf.group(sub)) collectDofs(srdf, model, *g, visited, dofs);
  }
}

}  // namespace

const Srdf::Group* Srdf::group(const std::string& name) const {
  for (const Group& g : groups) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

Srdf parseSrdfString(const std::string& xml, const Model& model, const std::string& sourceName) {
  return Reader(sourceName, model).read(xml);
}

Srdf loadSrdf(const std::string& path, const Model& model) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("SRDF file '" + path + "' is a directory");
  if (!fs::is_regular_file(path, ec)) throw InputError("SRDF file '" + path + "' does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("SRDF file '" + path + "' cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parseSrdfString(text.str(), model, path);
}

std::vector<std::pair<int, int>> disabledLinkPairs(const Srdf& srdf, const Model& model) {
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(srdf.disabledCollisions.size());
  for (const auto& [a, b] : srdf.disabledCollisions) {
    const int i = model.linkIndex(a), j = model.linkIndex(b);
    if (i < 0 || j < 0) {
      throw InputError(srdf.sourcePath + ": disabled pair '" + a + "'/'" + b +
                       "' names a link the model does not have");
    }
    pairs.emplace_back(std::min(i, j), std::max(i, j));
  }
  return pairs;
}

std::vector<int> groupDofs(const Srdf& srdf, const Model& model, const std::string& group) {
  const Srdf::Group* g = srdf.group(group);
  if (g == nullptr) throw InputError(srdf.sourcePath + ": no group named '" + group + "'");
  std::set<std::string> visited;
  std::set<int> dofs;
  collectDofs(srdf, model, *g, visited, dofs);
  return {dofs.begin(), dofs.end()};
}

}  // namespace qmp::robot
