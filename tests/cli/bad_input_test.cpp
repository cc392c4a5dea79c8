// The bad-input matrix: every case is a user's mistake, run through the
// built `qmp`. Each must exit with 2 and print exactly one line on stderr,
// "qmp: error: ...", that names the file (or the option) and the field.
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "../problem/arm_problem.h"
#include "cli_run.h"

namespace fs = std::filesystem;

namespace {

using qmp::test::armProblem;
using qmp::test::kErrorData;

/// A file of the case's folder; the text "<dir>" makes a folder instead.
using File = std::pair<std::string, std::string>;

struct BadCase {
  std::string name;
  std::vector<File> files;
  std::string args;                ///< after `qmp`, run in the case's folder
  std::vector<std::string> parts;  ///< each must be in the line
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.name; }

const std::string kDir = "<dir>";
const std::string kPlan = " --quiet --time-limit 1";

std::string arm(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  return armProblem(edits);
}

/// The arm with a floating base, for the base and sphere-level cases.
std::string floating(const std::string& start = "{base: {xyz: [0, 0, 2]}}",
                     const std::string& extra = "") {
  return "robot: {urdf: " + kErrorData +
         "arm.urdf, base: floating, bounds: {min: [-3, -3, -3], max: [3, 3, 3]}}\n" + extra +
         "start: " + start + "\ngoal: {base: {xyz: [1, 0, 2]}}\n";
}

/// A problem of the robot in `urdf` (a file of the case's folder).
std::string robotIn(const std::string& urdf) {
  return "robot: {urdf: " + urdf + "}\nstart: {joints: {}}\ngoal: {joints: {}}\n";
}

/// The arm's URDF with one text replaced.
std::string armUrdf(const std::string& from, const std::string& to) {
  std::string text = qmp::test::readFile(kErrorData + "arm.urdf");
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("no '" + from + "' in arm.urdf");
  return text.replace(at, from.size(), to);
}

const std::string kLinkA =
    "<robot name='r'><link name='a'><collision><geometry><box size='1 1 1'/></geometry>"
    "</collision></link>";

std::string cfg(const std::string& body) { return "[problem]\n" + body; }
const std::string kCfgRobot =
    "robot=" + std::string(QMP_SOURCE_DIR) + "/tests/problem/data/spec/meshes/robot.stl\n";
const std::string kCfgStates =
    "start.x=0\nstart.y=0\nstart.z=0\nstart.axis.x=0\nstart.axis.y=0\nstart.axis.z=1\n"
    "start.theta=0\ngoal.x=1\ngoal.y=0\ngoal.z=0\ngoal.axis.x=0\ngoal.axis.y=0\n"
    "goal.axis.z=1\ngoal.theta=0\n";

std::vector<BadCase> cases() {
  const std::string post = "{name: post, box: [0.2, 0.2, 1]";
  std::vector<BadCase> c = {
      // The layout of the file.
      {"MalformedYaml",
       {{"p.yaml", "robot: {urdf: a\nstart: [1, 2\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "malformed YAML"}},
      {"EmptyFile", {{"p.yaml", ""}}, "plan p.yaml" + kPlan, {"p.yaml: ", "empty"}},
      {"TopLevelList", {{"p.yaml", "- a\n- b\n"}}, "plan p.yaml" + kPlan, {"p.yaml:", "top level"}},
      {"UnknownTopLevelKey",
       {{"p.yaml", arm({{"world:", "planer: {}\nworld:"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:2:1: ", "unknown key 'planer'"}},
      {"DuplicateKey",
       {{"p.yaml", arm({{"world:", "start: {}\nworld:"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "duplicate key 'start'"}},
      {"ProblemFileIsADirectory",
       {{"p.yaml", kDir}},
       "plan p.yaml" + kPlan,
       {"p.yaml: ", "is a directory"}},
      {"ProblemFileMissing", {}, "plan nosuch.yaml" + kPlan, {"nosuch.yaml"}},
      {"NonUtf8Name",
       {{"p.yaml", "name: bad\xff\xfename\n" + arm()}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "name: not valid UTF-8"}},
      {"NonUtf8ObstacleName",
       {{"p.yaml", arm({{"name: post", "name: \"p\xc3\x28st\""}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "world[0].name: not valid UTF-8"}},
      // robot.
      {"RobotNotAMap",
       {{"p.yaml", "robot: 5\nstart: {}\ngoal: {}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot: expected a map"}},
      {"MissingRobot",
       {{"p.yaml", "start: {}\ngoal: {}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml", "missing required field robot"}},
      {"MissingUrdf",
       {{"p.yaml", "robot: {base: fixed}\nstart: {}\ngoal: {}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml", "missing required field robot.urdf"}},
      {"UnknownRobotKey",
       {{"p.yaml", arm({{"arm.urdf}", "arm.urdf, srfd: x}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "unknown key 'srfd' in robot"}},
      {"UrdfMissing",
       {{"p.yaml", arm({{kErrorData + "arm.urdf", "gone.urdf"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.urdf: file not found: "}},
      {"UrdfIsADirectory",
       {{"d.urdf", kDir}, {"p.yaml", arm({{kErrorData + "arm.urdf", "d.urdf"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.urdf: is a directory"}},
      {"UnknownBase",
       {{"p.yaml", arm({{"arm.urdf}", "arm.urdf, base: flying}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.base", "'flying'"}},
      {"BoundsOfAFixedBase",
       {{"p.yaml", arm({{"arm.urdf}", "arm.urdf, bounds: {min: [0, 0, 0], max: [1, 1, 1]}}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.bounds: a fixed base has no bounds"}},
      {"BoundsMinAboveMax",
       {{"p.yaml", floating().replace(floating().find("max: [3, 3, 3]"), 14, "max: [3, -4, 3]")}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.bounds: min must be below max", "axis y"}},
      {"PackagePathMissing",
       {{"p.yaml", arm({{"arm.urdf}", "arm.urdf, package_path: nodir}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.package_path: folder not found: "}},
      {"PackagePathIsAFile",
       {{"f.txt", "x"}, {"p.yaml", arm({{"arm.urdf}", "arm.urdf, package_path: [f.txt]}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.package_path[0]: folder not found: "}},
      // robot.srdf.
      {"SrdfMissing",
       {{"p.yaml", arm({{"arm.urdf}", "arm.urdf, srdf: gone.srdf}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.srdf: file not found: "}},
      {"SrdfIsADirectory",
       {{"s.srdf", kDir}, {"p.yaml", arm({{"arm.urdf}", "arm.urdf, srdf: s.srdf}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:1:", "robot.srdf: is a directory"}},
      {"SrdfOfAnotherRobot",
       {{"s.srdf", "<robot name='panda'><disable_collisions link1='base' link2='upper'/></robot>"},
        {"p.yaml", arm({{"arm.urdf}", "arm.urdf, srdf: s.srdf}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.srdf: ", "s.srdf", "'panda'", "another robot"}},
      {"SrdfLinkNotInTheUrdf",
       {{"p.yaml", arm({{"arm.urdf}", "arm.urdf, srdf: " + kErrorData + "ghost.srdf}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.srdf: ", "ghost.srdf", "link 'ghost'"}},
      {"SrdfMalformed",
       {{"s.srdf", "<robot name='arm'><group"},
        {"p.yaml", arm({{"arm.urdf}", "arm.urdf, srdf: s.srdf}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.srdf: ", "s.srdf", "malformed XML"}},
      {"SrdfUnknownJointInGroup",
       {{"s.srdf", "<robot name='arm'><group name='g'><joint name='wrist'/></group></robot>"},
        {"p.yaml", arm({{"arm.urdf}", "arm.urdf, srdf: s.srdf}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.srdf: ", "s.srdf", "joint 'wrist'"}},
      // The URDF itself.
      {"UrdfMalformed",
       {{"p.yaml", robotIn(kErrorData + "malformed.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "malformed.urdf (line 3)", "malformed XML"}},
      {"UrdfWithoutLinks",
       {{"r.urdf", "<robot name='r'></robot>"}, {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "no <link>"}},
      {"UrdfNanLimit",
       {{"r.urdf", armUrdf("lower=\"-3\"", "lower=\"nan\"")}, {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "joint 'shoulder'", "lower"}},
      {"UrdfFloatingJoint",
       {{"r.urdf", armUrdf("type=\"revolute\"", "type=\"floating\"")},
        {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "joint 'shoulder'", "floating"}},
      {"UrdfUnknownJointType",
       {{"r.urdf", armUrdf("type=\"revolute\"", "type=\"hinge\"")}, {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "unknown type 'hinge'"}},
      {"UrdfTwoRoots",
       {{"r.urdf", kLinkA + "<link name='b'/></robot>"}, {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "one root link"}},
      {"UrdfUndeclaredChild",
       {{"r.urdf", armUrdf("<child link=\"lower\"/>", "<child link=\"forearm\"/>")},
        {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "'forearm' is not declared"}},
      {"UrdfRevoluteWithoutLimit",
       {{"r.urdf", armUrdf("<limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/>", "")},
        {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "has no <limit>"}},
      {"UrdfLowerAboveUpper",
       {{"r.urdf", armUrdf("lower=\"-3\"", "lower=\"4\"")}, {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "lower 4 is above upper 3"}},
      {"UrdfZeroAxis",
       {{"r.urdf", armUrdf("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>")},
        {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "r.urdf", "zero <axis>"}},
      {"UrdfMeshMissing",
       {{"r.urdf", kLinkA.substr(0, kLinkA.find("<box")) + "<mesh filename='gone.stl'/>" +
                       kLinkA.substr(kLinkA.find("</geometry>")) + "</robot>"},
        {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "link 'a' collision mesh", "does not exist"}},
      {"UrdfMeshIsADirectory",
       {{"m.stl", kDir},
        {"r.urdf", kLinkA.substr(0, kLinkA.find("<box")) + "<mesh filename='m.stl'/>" +
                       kLinkA.substr(kLinkA.find("</geometry>")) + "</robot>"},
        {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "link 'a' collision mesh", "is a directory"}},
      {"UrdfUnknownPackage",
       {{"r.urdf", kLinkA.substr(0, kLinkA.find("<box")) +
                       "<mesh filename='package://nopkg/m.stl'/>" +
                       kLinkA.substr(kLinkA.find("</geometry>")) + "</robot>"},
        {"p.yaml", robotIn("r.urdf")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: robot.urdf: ", "package 'nopkg'"}},
      // world.
      {"WorldNotAList",
       {{"p.yaml", arm({{"world:\n  - " + post + ", pose: {xyz: [0, 1.5, 0]}}", "world: 3"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "world: expected a list of shapes"}},
      {"ShapeUnknownKey",
       {{"p.yaml", arm({{"box: [0.2", "bx: [0.2"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "unknown key 'bx' in world[0]"}},
      {"BoxShortList",
       {{"p.yaml", arm({{"box: [0.2, 0.2, 1]", "box: [0.2, 0.2]"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "world[0].box: expected a list of 3 numbers"}},
      {"BoxNotANumber",
       {{"p.yaml", arm({{"box: [0.2, 0.2, 1]", "box: [0.2, wide, 1]"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "world[0].box[1]: expected a number, got 'wide'"}},
      {"MeshMissing",
       {{"p.yaml", arm({{post, "{name: shelf, mesh: gone.stl"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "world[0].mesh: file not found: "}},
      {"MeshIsADirectory",
       {{"m.stl", kDir}, {"p.yaml", arm({{post, "{name: shelf, mesh: m.stl"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "world[0].mesh: is a directory"}},
      {"MeshMalformed",
       {{"p.yaml", arm({{post, "{name: shelf, mesh: " + kErrorData + "malformed.stl"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: world[0].mesh: ", "malformed.stl': cannot be read"}},
      {"MeshEmpty",
       {{"e.stl", ""}, {"p.yaml", arm({{post, "{name: shelf, mesh: e.stl"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: world[0].mesh: ", "e.stl': cannot be read"}},
      {"MeshWithoutTriangles",
       {{"p.yaml", arm({{post, "{name: shelf, mesh: " + kErrorData + "no_facets.stl"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: world[0].mesh: ", "no triangles"}},
      {"WorldUrdfMissing",
       {{"p.yaml", arm({{"world:", "world_urdf: gone.urdf\nworld:"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "world_urdf: file not found"}},
      // start and goal.
      {"MissingStart",
       {{"p.yaml", "robot: {urdf: " + kErrorData + "arm.urdf}\ngoal: {}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml", "missing required field start"}},
      {"MissingGoal",
       {{"p.yaml", "robot: {urdf: " + kErrorData + "arm.urdf}\nstart: {}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml", "missing required field goal"}},
      {"UnknownJoint",
       {{"p.yaml", arm({{"elbow: 0}", "wrist: 0}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: start.joints: ", "unknown joint 'wrist'"}},
      {"JointNotANumber",
       {{"p.yaml", arm({{"elbow: 0}", "elbow: bent}"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "start.joints.elbow", "'bent'"}},
      {"JointOutOfLimits",
       {{"p.yaml", arm({{"elbow: 0.5", "elbow: -3.5"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: goal.joints: ", "joint 'elbow' = -3.5 is outside its limits [-3, 3]"}},
      {"StartInCollision",
       {{"p.yaml", arm({{"shoulder: 0,", "shoulder: 1.5707963,"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: start: ", "in collision", "obstacle 'post'"}},
      {"GoalInSelfCollision",
       {{"p.yaml", arm({{"elbow: 0.5", "elbow: 3"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: goal: ", "link 'base' touches link 'lower'"}},
      {"BaseOfAFixedRobot",
       {{"p.yaml", arm({{"start: {joints", "start: {base: {xyz: [0, 0, 0]}, joints"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "start.base"}},
      {"FloatingBaseMissing",
       {{"p.yaml", floating("{joints: {}}")}},
       "plan p.yaml" + kPlan,
       {"p.yaml", "start.base"}},
      {"BaseOutOfBounds",
       {{"p.yaml", floating("{base: {xyz: [0, -4, 2]}}")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: start.base: ", "y = -4 is outside the base bounds [-3, 3]"}},
      {"RpyAndQuaternion",
       {{"p.yaml", floating("{base: {xyz: [0, 0, 2], rpy: [0, 0, 0], quaternion: [0, 0, 0, 1]}}")}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "start.base", "rpy", "quaternion"}},
      {"ZeroQuaternion",
       {{"p.yaml", floating("{base: {xyz: [0, 0, 2], quaternion: [0, 0, 0, 0]}}")}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "start.base.quaternion"}},
      // levels.
      {"FullLevelFirst",
       {{"p.yaml", floating("{base: {xyz: [0, 0, 2]}}", "levels: [full, {sphere: {}}]\n")}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "levels"}},
      {"SphereLevelOfAFixedBase",
       {{"p.yaml", arm({{"world:", "levels: [{sphere: {}}, full]\nworld:"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "levels[0]", "floating"}},
      {"SphereLevelUnknownLink",
       {{"p.yaml",
         floating("{base: {xyz: [0, 0, 2]}}", "levels: [{sphere: {link: nolink}}, full]\n")}},
       "plan p.yaml" + kPlan,
       {"p.yaml: levels[0].sphere.link: ", "unknown link 'nolink'"}},
      {"UnreadableSpace",
       {{"p.yaml", arm({{"world:", "levels: [{urdf: " + kErrorData +
                                       "arm.urdf, space: SE4}, full]\nworld:"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "levels[0].space", "SE4"}},
      {"LevelsDoNotNest",
       {{"p.yaml", arm({{"world:", "levels: [{joints: [elbow]}, {joints: [shoulder]}]\nworld:"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml: levels: ", "levels 1 and 2 do not nest"}},
      {"UnknownLevelJoint",
       {{"p.yaml", arm({{"world:", "levels: [{joints: [wrist]}, full]\nworld:"}})}},
       "plan p.yaml" + kPlan,
       {"p.yaml", "levels[0]", "'wrist'"}},
      // planner and benchmark.
      {"TimeLimitNegative",
       {{"p.yaml", arm() + "planner: {time_limit: -1}\n"}},
       "plan p.yaml --quiet",
       {"p.yaml:", "planner.time_limit: expected a positive number"}},
      {"TimeLimitHuge",
       {{"p.yaml", arm() + "planner: {time_limit: 1e10}\n"}},
       "plan p.yaml --quiet",
       {"p.yaml:", "planner.time_limit: at most 1e7 seconds"}},
      {"SeedNegative",
       {{"p.yaml", arm() + "planner: {seed: -1}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "planner.seed: expected a whole number from 0 to 4294967295"}},
      {"SeedTooLarge",
       {{"p.yaml", arm() + "planner: {seed: 4294967296}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "planner.seed: expected a whole number from 0 to 4294967295"}},
      {"MotionResolutionZero",
       {{"p.yaml", arm() + "planner: {motion_resolution: 0}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "planner.motion_resolution: expected a positive number"}},
      {"UnknownPlannerKey",
       {{"p.yaml", arm() + "planner: {nmae: qmp}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "unknown key 'nmae' in planner"}},
      {"UnknownPlannerName",
       {{"p.yaml", arm() + "planner: {name: rrtsharp}\n"}},
       "plan p.yaml" + kPlan,
       {"'rrtsharp'"}},
      {"UnknownPlannerParameter",
       {{"p.yaml", arm() + "planner: {parameters: {rnage: 1}}\n"}},
       "plan p.yaml --planner qmp" + kPlan,
       {"'rnage'"}},
      {"BenchmarkRunCountZero",
       {{"p.yaml", arm() + "benchmark: {run_count: 0}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "benchmark.run_count: expected a positive whole number"}},
      {"BenchmarkTimeLimitHuge",
       {{"p.yaml", arm() + "benchmark: {time_limit: 1e9}\n"}},
       "plan p.yaml" + kPlan,
       {"p.yaml:", "benchmark.time_limit: at most 1e7 seconds"}},
      // OMPL.app .cfg files.
      {"CfgMissingRobot", {{"p.cfg", cfg(kCfgStates)}}, "plan p.cfg" + kPlan, {"p.cfg", "robot"}},
      {"CfgBadNumber",
       {{"p.cfg", cfg(kCfgRobot + "start.x=zero\n")}},
       "plan p.cfg" + kPlan,
       {"p.cfg:3: [problem] start.x: expected a number, got 'zero'"}},
      {"CfgRobotIsADirectory",
       {{"m.stl", kDir}, {"p.cfg", cfg("robot=m.stl\n" + kCfgStates)}},
       "plan p.cfg" + kPlan,
       {"p.cfg:2: [problem] robot: is a directory"}},
      {"CfgRobotMissing",
       {{"p.cfg", cfg("robot=gone.stl\n" + kCfgStates)}},
       "plan p.cfg" + kPlan,
       {"p.cfg:2: [problem] robot: file not found"}},
      {"CfgNonUtf8Name",
       {{"p.cfg", cfg(kCfgRobot + "name=ab\xff\n" + kCfgStates)}},
       "plan p.cfg" + kPlan,
       {"p.cfg:3: [problem] name: not valid UTF-8"}},
      {"CfgLineWithoutEquals",
       {{"p.cfg", cfg(kCfgRobot + "start.x 0\n")}},
       "plan p.cfg" + kPlan,
       {"p.cfg:3"}},
      {"CfgIsADirectory", {{"p.cfg", kDir}}, "plan p.cfg" + kPlan, {"p.cfg: ", "is a directory"}},
      {"CfgBenchmarkTimeLimitHuge",
       {{"p.cfg", cfg(kCfgRobot + kCfgStates) + "[benchmark]\ntime_limit=1e12\n"}},
       "plan p.cfg" + kPlan,
       {"p.cfg:", "[benchmark] time_limit: at most 1e7"}},
      // Options.
      {"TimeLimitOptionHuge",
       {},
       "plan builtin:hypercube-4 --quiet --time-limit 1e10",
       {"--time-limit", "at most 1e7", "'1e10'"}},
      {"TimeLimitOptionNan",
       {},
       "plan builtin:hypercube-4 --quiet --time-limit nan",
       {"--time-limit", "'nan'"}},
      {"SeedOptionNegative", {}, "plan builtin:hypercube-4 --quiet --seed -1", {"--seed"}},
      {"SeedOptionTooLarge",
       {},
       "plan builtin:hypercube-4 --quiet --seed 4294967296",
       {"--seed", "'4294967296'"}},
      {"PackagePathOptionMissing",
       {{"p.yaml", arm()}},
       "plan p.yaml --package-path /nonexistent" + kPlan,
       {"--package-path", "/nonexistent"}},
      {"LevelsPackagePathOptionMissing",
       {{"p.yaml", arm()}},
       "levels p.yaml --package-path /nonexistent",
       {"--package-path", "/nonexistent"}},
      {"OutputIsADirectory",
       {{"out", kDir}},
       "plan builtin:hypercube-4 --quiet --output out",
       {"'out'", "is a directory"}},
      {"ViewOfADirectory", {{"r.json", kDir}}, "view r.json", {"r.json: is a directory"}},
      // qmp check.
      {"CheckMalformedJson",
       {{"p.yaml", arm()}, {"r.json", "{\"waypoints\": [[0, 0],"}},
       "check p.yaml r.json",
       {"r.json: not valid JSON"}},
      {"CheckWithoutWaypoints",
       {{"p.yaml", arm()}, {"r.json", "{\"status\": \"solved\"}"}},
       "check p.yaml r.json",
       {"r.json: waypoints: missing"}},
      {"CheckWaypointOfTheWrongSize",
       {{"p.yaml", arm()}, {"r.json", "{\"waypoints\": [[0, 0], [1]]}"}},
       "check p.yaml r.json",
       {"r.json: waypoints[1]: expected a list of 2 numbers"}},
      {"CheckPathIsADirectory",
       {{"p.yaml", arm()}, {"r.json", kDir}},
       "check p.yaml r.json",
       {"r.json: is a directory"}},
      {"CheckStepZero",
       {{"p.yaml", arm()}, {"r.json", "{\"waypoints\": [[0, 0]]}"}},
       "check p.yaml r.json --step 0",
       {"--step"}},
  };
  return c;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitsWith2AndOneLineNamingTheFileAndTheField) {
  const BadCase& c = GetParam();
  const qmp::test::ScratchDir dir("bad_" + c.name);
  for (const auto& [name, text] : c.files) {
    if (text == kDir) {
      fs::create_directories(dir.path() / name);
    } else {
      std::ofstream(dir.path() / name, std::ios::binary) << text;
    }
  }
  const qmp::test::QmpRun r = qmp::test::runQmp(dir.path(), c.args);
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(!r.err.empty() && r.err.find('\n') == r.err.size() - 1) << r.err;
  EXPECT_EQ(r.err.rfind("qmp: error: ", 0), 0u) << r.err;
  for (const std::string& part : c.parts)
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in: " << r.err;
}

INSTANTIATE_TEST_SUITE_P(Matrix, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return info.param.name;
                         });

TEST(BadInputMatrix, HasAtLeastSixtyCases) { EXPECT_GE(cases().size(), 60u); }

}  // namespace
