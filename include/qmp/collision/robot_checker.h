/// @file
/// @brief Is a robot configuration free? Links against the world's
/// obstacles, and links against each other.
///
/// Which link pairs are checked for self-collision: both links active, both
/// with shapes, the pair not disabled (the SRDF's disable_collisions), and
/// the links not attached to each other. Links joined by fixed joints form
/// one rigid body, which never moves against itself, so two links of one
/// rigid body are never checked (for example Baxter's torso and pedestal);
/// two rigid bodies joined by one moving joint are adjacent and not checked
/// either, since their shapes touch at the joint by design (for example
/// Panda's hand, fixed to link 8 and link 7, against link 6).
///
/// Threads: the model, geometry and world are shared const, and the queries
/// are safe to call from several threads at once. Each query writes link
/// and shape poses into a Scratch: either one the caller passes (made by
/// makeScratch(), one per thread), or the calling thread's own (PerThread,
/// built on a thread's first query, then reused without allocation).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "qmp/collision/per_thread.h"
#include "qmp/collision/robot_geometry.h"
#include "qmp/collision/world.h"
#include "qmp/robot/model.h"

namespace qmp::collision {

/// A touching pair, for messages like "start in collision: link 'panda_hand'
/// touches obstacle 'table'".
struct Contact {
  enum class Kind { Obstacle, Link };
  std::string linkA;  ///< the robot link
  std::string other;  ///< the obstacle or the other link
  Kind kind{Kind::Obstacle};
};

/// "link 'panda_hand' touches obstacle 'table'" or "... touches link 'x'".
std::string describe(const Contact& contact);

/// Rigid-body id of each link: links joined by fixed joints share one.
std::vector<int> rigidBodies(const robot::Model& model);

class RobotCollisionChecker {
 public:
  using LinkPairs = std::vector<std::pair<std::string, std::string>>;

  /// @param activeLinks one flag per model link; only active links are
  ///   checked (a nested robot's level). Empty: all links.
  /// @param disabledPairs link pairs never checked against each other
  ///   (from the SRDF); names that are not links of the model are skipped
  ///   with a warning.
  RobotCollisionChecker(std::shared_ptr<const robot::Model> model,
                        std::shared_ptr<const World> world, std::vector<bool> activeLinks = {},
                        const LinkPairs& disabledPairs = {}, bool selfCollision = true);
  /// Same, with shapes built beforehand: the constructor above builds (and
  /// loads the meshes of) a RobotGeometry of its own each time, so levels
  /// and threads should share one through this constructor, or copy.
  RobotCollisionChecker(std::shared_ptr<const robot::Model> model,
                        std::shared_ptr<const RobotGeometry> geometry,
                        std::shared_ptr<const World> world, std::vector<bool> activeLinks = {},
                        const LinkPairs& disabledPairs = {}, bool selfCollision = true);

  /// True if no active link touches an obstacle or (with self-collision) a
  /// checked link. @param base world pose of the root link; @param q the
  /// model's dofs (model.dofCount() values).
  bool isFree(const Eigen::Isometry3d& base, const double* q) const;

  /// Poses computed by a query: one per thread, never shared between
  /// threads at once.
  struct Scratch {
    explicit Scratch(const robot::Model& model, std::size_t shapeCount);
    robot::Data data;
    std::vector<Eigen::Isometry3d> shapePose;
    std::vector<Aabb> shapeBox;
    std::vector<int> hits;
  };
  /// A Scratch sized for this checker.
  Scratch makeScratch() const;
  /// isFree with the caller's scratch (no thread-local lookup).
  bool isFree(const Eigen::Isometry3d& base, const double* q, Scratch& scratch) const;

  /// Every touching pair (one entry per link pair or link-obstacle pair),
  /// obstacles first.
  std::vector<Contact> contacts(const Eigen::Isometry3d& base, const double* q) const;
  std::vector<Contact> contacts(const Eigen::Isometry3d& base, const double* q,
                                Scratch& scratch) const;

  const robot::Model& model() const { return *model_; }
  const std::shared_ptr<const robot::Model>& modelPtr() const { return model_; }
  const RobotGeometry& geometry() const { return *geometry_; }
  const std::shared_ptr<const RobotGeometry>& geometryPtr() const { return geometry_; }
  const World& world() const { return *world_; }
  const std::vector<bool>& activeLinks() const { return active_; }
  /// The link pairs checked for self-collision (indices, first < second).
  const std::vector<std::pair<int, int>>& selfPairs() const { return selfLinkPairs_; }

 private:
  void placeShapes(const Eigen::Isometry3d& base, const double* q, Scratch& scratch) const;
  bool shapesTouch(std::size_t a, std::size_t b, const Scratch& scratch) const;

  std::shared_ptr<const robot::Model> model_;
  std::shared_ptr<const RobotGeometry> geometry_;
  std::shared_ptr<const World> world_;
  std::vector<bool> active_;
  std::vector<int> activeShapes_;  ///< shape indices of active links
  std::vector<int> posedLinks_;    ///< the links of active shapes and their ancestors
  std::vector<std::pair<int, int>> selfLinkPairs_;   ///< link indices
  std::vector<std::pair<int, int>> selfShapePairs_;  ///< shape indices

  PerThread<Scratch> scratch_;  ///< for the queries without a Scratch argument
};

}  // namespace qmp::collision
