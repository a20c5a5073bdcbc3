#pragma once
// Collision checking with FCL: self-collision between non-adjacent links, and
// the robot against its environment (an occupancy octree, e.g. the planner's
// coarse map, and a ground plane), all in the world frame of the model's base
// pose.
//
// A checker moves FCL objects while checking, so one checker must not be used
// by two threads at once: copy it (copies are independent and cheap enough to
// make one per thread; they share the read-only octree).

#include <fvp/robot/joints.hpp>
#include <fvp/robot/robot_model.hpp>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace octomap {
class OcTree;
}

namespace fvp {

/// What touched what: two link names, or a link and "environment" / "ground".
struct Contact {
  std::string first;
  std::string second;
};

class CollisionChecker {
 public:
  /// Keeps a reference to `model` (its base pose is read at every check); the
  /// model must outlive the checker. No environment; ground plane at world z = 0.
  explicit CollisionChecker(const RobotModel& model);
  CollisionChecker(const CollisionChecker& other);
  CollisionChecker& operator=(const CollisionChecker& other);
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;
  ~CollisionChecker();

  /// The obstacle map in world coordinates: voxels with occupancy probability
  /// above `occupied_probability` are obstacles (docs/design.md#dual-map: occupied p > 0.6);
  /// unknown space is not. nullptr removes the environment. The octree is
  /// read at every check (not copied): after changing it in place, make no
  /// check concurrently with the change.
  void setEnvironment(std::shared_ptr<const octomap::OcTree> octree,
                      double occupied_probability = 0.6);
  bool hasEnvironment() const;
  /// Ground plane z = height in world (everything below is solid), or none.
  /// The root rigid body (the slider rail standing on the ground) is exempt.
  void setGroundPlane(std::optional<double> height);
  std::optional<double> groundPlane() const;

  bool selfCollision(const JointVector& q) const;
  bool environmentCollision(const JointVector& q) const;  // octree and ground
  bool inCollision(const JointVector& q) const {
    return selfCollision(q) || environmentCollision(q);
  }
  /// The first contact found (self first, then ground, then octree), if any.
  std::optional<Contact> firstContact(const JointVector& q) const;

  /// The link pairs tested for self-collision (indices into model.links()).
  const std::vector<std::pair<int, int>>& selfPairs() const;
  const RobotModel& model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fvp
