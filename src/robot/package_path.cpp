#include "qmp/robot/package_path.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <tinyxml2.h>

#include "qmp/error.h"

namespace fs = std::filesystem;

namespace qmp::robot {
namespace {

constexpr const char* kPackageScheme = "package://";
constexpr const char* kFileScheme = "file://";

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

bool isDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool pathExists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

std::string absoluteNormal(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) abs = p;
  return abs.lexically_normal().string();
}

std::string relativeToBase(const std::string& path, const std::string& relativeTo) {
  const fs::path p(path);
  if (p.is_absolute()) return absoluteNormal(p);
  return absoluteNormal(fs::path(relativeTo) / p);
}

std::string joined(const std::vector<std::string>& dirs) {
  if (dirs.empty()) return "the package path is empty";
  std::string out = "searched ";
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (i > 0) out += ", ";
    out += dirs[i];
  }
  return out;
}

}  // namespace

std::string packageXmlName(const std::string& dir) {
  const fs::path file = fs::path(dir) / "package.xml";
  if (!pathExists(file)) return {};
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS) return {};
  const tinyxml2::XMLElement* root = doc.FirstChildElement("package");
  if (root == nullptr) return {};
  const tinyxml2::XMLElement* name = root->FirstChildElement("name");
  if (name == nullptr || name->GetText() == nullptr) return {};
  return trim(name->GetText());
}

PackagePath PackagePath::fromEnvironment() {
  PackagePath path;
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) path.addList(env);
  return path;
}

void PackagePath::add(const std::string& dir) {
  if (!dir.empty()) dirs.push_back(dir);
}

void PackagePath::addList(const std::string& colonSeparated) {
  std::size_t start = 0;
  while (start <= colonSeparated.size()) {
    const std::size_t end = colonSeparated.find(':', start);
    const std::size_t stop = end == std::string::npos ? colonSeparated.size() : end;
    add(colonSeparated.substr(start, stop - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

std::vector<std::string> PackagePath::packageRoots(const std::string& name) const {
  std::vector<std::string> roots;
  auto push = [&roots](const fs::path& p) {
    const std::string s = absoluteNormal(p);
    for (const std::string& r : roots) {
      if (r == s) return;
    }
    roots.push_back(s);
  };
  for (const std::string& d : dirs) {
    const fs::path dir(d);
    if (!isDirectory(dir)) continue;
    if (isDirectory(dir / name)) push(dir / name);
    const fs::path normal = dir.lexically_normal();
    const std::string base = normal.has_filename() ? normal.filename().string()
                                                   : normal.parent_path().filename().string();
    if (base == name || packageXmlName(d) == name) push(dir);
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->is_directory(ec) && packageXmlName(it->path().string()) == name) push(it->path());
    }
  }
  return roots;
}

std::string PackagePath::resolve(const std::string& uri, const std::string& relativeTo) const {
  if (startsWith(uri, kPackageScheme)) {
    const std::string rest = uri.substr(std::string(kPackageScheme).size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    if (name.empty()) throw InputError("'" + uri + "' names no package");
    const std::vector<std::string> roots = packageRoots(name);
    if (roots.empty()) {
      throw InputError("package '" + name + "' of '" + uri + "' not found (" + joined(dirs) +
                       "; set ROS_PACKAGE_PATH or the problem's package path)");
    }
    for (const std::string& root : roots) {
      const fs::path candidate = fs::path(root) / inside;
      if (pathExists(candidate)) return absoluteNormal(candidate);
    }
    return absoluteNormal(fs::path(roots.front()) / inside);
  }
  if (startsWith(uri, kFileScheme)) {
    return relativeToBase(uri.substr(std::string(kFileScheme).size()), relativeTo);
  }
  const std::size_t scheme = uri.find("://");
  if (scheme != std::string::npos) {
    throw InputError("'" + uri +
                     "' has an unsupported URI scheme (use package://, file:// or a path)");
  }
  return relativeToBase(uri, relativeTo);
}

}  // namespace qmp::robot
