/// @file
/// @brief The parts of a MoveIt SRDF that planning uses: link pairs whose
/// collisions are not checked, and named groups of joints.
///
/// Every link and joint name is checked against the Model. A name the URDF
/// does not have is an InputError: the Panda and Baxter SRDFs shipped in
/// shared/assets name only links of their URDFs, so an unknown name means
/// the SRDF belongs to another robot (or another version of it), and
/// silently skipping its pairs would check fewer collisions than intended.
/// Elements planning does not use (group_state, end_effector,
/// virtual_joint, passive_joint) are skipped.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "qmp/robot/model.h"

namespace qmp::robot {

struct Srdf {
  struct Chain {
    std::string baseLink, tipLink;
  };
  struct Group {
    std::string name;
    std::vector<std::string> joints;
    std::vector<std::string> links;
    std::vector<Chain> chains;
    std::vector<std::string> subgroups;  ///< names of other groups
  };

  std::string sourcePath;
  std::vector<std::pair<std::string, std::string>> disabledCollisions;
  std::vector<Group> groups;
  /// Non-fatal findings, e.g. a robot name that differs from the URDF's.
  std::vector<std::string> warnings;

  const Group* group(const std::string& name) const;
};

/// @throws qmp::InputError naming the file (and line) for a missing file,
/// malformed XML, a missing attribute, or a link/joint/group name unknown to
/// `model`.
Srdf loadSrdf(const std::string& path, const Model& model);
/// Same, from text; `sourceName` is used in messages.
Srdf parseSrdfString(const std::string& xml, const Model& model,
                     const std::string& sourceName = "<SRDF string>");

/// disabledCollisions as link index pairs (smaller index first).
std::vector<std::pair<int, int>> disabledLinkPairs(const Srdf& srdf, const Model& model);

/// The dofs a group moves, ascending and without repeats: its joints, the
/// parent joints of its links, the joints of its chains, and its subgroups'
/// dofs (fixed and mimic joints contribute nothing).
/// @throws qmp::InputError if there is no such group.
std::vector<int> groupDofs(const Srdf& srdf, const Model& model, const std::string& group);

}  // namespace qmp::robot
