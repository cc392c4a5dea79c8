// libFuzzer harness of the URDF reader with an SRDF: the input is a URDF,
// then (after the first "<!--SRDF-->", if any) an SRDF for it. The first
// byte picks the base type. The model's SRDF is read, its disabled pairs
// resolved and every group's dofs collected, and the model's kinematics
// evaluated at its lower limits.
// InputError is the expected answer to bad input; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_input.h"
#include "qmp/error.h"
#include "qmp/robot/model.h"
#include "qmp/robot/package_path.h"
#include "qmp/robot/srdf.h"
#include "qmp/robot/urdf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const qmp::fuzz::Scratch scratch("urdf", {QMP_SOURCE_DIR "/tests/problem/data/spec"});
  if (size == 0) return 0;
  const auto base = static_cast<qmp::robot::BaseType>(data[0] % 3);
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::size_t split = text.find("<!--SRDF-->");
  const std::string urdf = text.substr(0, split);
  try {
    qmp::robot::PackagePath packages;
    packages.add(scratch.dir().string());
    const qmp::robot::Model model =
        qmp::robot::parseUrdfString(urdf, scratch.dir().string(), packages, base, "fuzz.urdf");
    std::vector<double> q;
    for (const int j : model.dofJoints) q.push_back(model.joints[static_cast<std::size_t>(j)].lower);
    qmp::robot::Data pose(model);
    qmp::robot::forwardKinematics(model, pose, Eigen::Isometry3d::Identity(), q.data());
    if (split == std::string::npos) return 0;
    const qmp::robot::Srdf srdf =
        qmp::robot::parseSrdfString(text.substr(split), model, "fuzz.srdf");
    qmp::robot::disabledLinkPairs(srdf, model);
    for (const auto& group : srdf.groups) qmp::robot::groupDofs(srdf, model, group.name);
  } catch (const qmp::InputError&) {
  }
  return 0;
}
