#pragma once
// Camera-pose IK of the whole robot: the analytic UR5 solutions combined with
// a search over the slider position, choosing the collision-free solution
// nearest (in travel time) to the current joints.

#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/robot/joints.hpp>
#include <fvp/robot/robot_model.hpp>
#include <fvp/robot/ur5_ik.hpp>
#include <string>
#include <vector>

namespace fvp {

class CollisionChecker;

struct IkOptions {
  /// Slider positions tried, evenly spaced over its travel; the current slider
  /// position is always tried too.
  int slider_samples = 41;
  /// Reject solutions in collision (needs a checker).
  bool check_collisions = true;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void IkOptions::validate() const {
  requireOption("IkOptions", "slider_samples", slider_samples, Range::closed(1, 100000));
}

struct IkResult {
  enum class Status { Ok, Unreachable, InCollision };
  Status status = Status::Unreachable;
  std::string reason;  // empty when ok
  JointVector joints = JointVector::Zero();
  int solutions = 0;  // kinematic solutions found within limits
  int rejected_in_collision = 0;
  bool ok() const { return status == Status::Ok; }
};

class InverseKinematics {
 public:
  /// Verifies the model against `geometry` (Ur5Geometry::verify, throws
  /// fvp::Error) and precomputes the fixed transforms around the arm. Keeps a
  /// reference to `model`, which must outlive this object (its base pose is
  /// read at every call).
  explicit InverseKinematics(const RobotModel& model, const Ur5Geometry& geometry = {});

  /// Every solution within joint limits with the slider at `slider` for the
  /// world <- camera pose `camera`; each revolute angle is the one of its 2*pi
  /// equivalents within limits nearest to `near`.
  std::vector<JointVector> solveAtSlider(const Pose& camera, double slider,
                                         const JointVector& near) const;
  /// Solutions over the slider search, sorted nearest-first to `current`.
  std::vector<JointVector> solveAll(const Pose& camera, const JointVector& current,
                                    const IkOptions& options = {}) const;
  /// The nearest solution that is collision-free under `checker` (may be null
  /// when options.check_collisions is false).
  IkResult solve(const Pose& camera, const JointVector& current, const CollisionChecker* checker,
                 const IkOptions& options = {}) const;

  const RobotModel& model() const { return model_; }

 private:
  const RobotModel& model_;
  Ur5Geometry geometry_;
  Pose flange_from_camera_;  // fixed, from the URDF
};

}  // namespace fvp
