#pragma once
// Joint-space motion planning with OMPL (RRTConnect by default) under FCL
// state validity, then path simplification and time parameterisation under the
// joint velocity and acceleration limits. A failure is a status with a reason,
// not an exception. Plans are repeatable: the same inputs and seed give the
// same path (as long as the planner finishes within its time limit).

#include <cstdint>
#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/inverse_kinematics.hpp>
#include <fvp/robot/joints.hpp>
#include <fvp/robot/robot_model.hpp>
#include <fvp/robot/trajectory.hpp>
#include <memory>
#include <string>

namespace fvp {

struct PlanOptions {
  /// OMPL geometric planner: RRTConnect, RRT, RRTstar, PRM, KPIECE1, BKPIECE1,
  /// LBKPIECE1, EST, SBL (the anytime ones, RRTstar and PRM, use the whole time limit).
  std::string planner = "RRTConnect";
  /// Seconds of search before giving up (NoPath).
  double time_limit = 1.0;
  /// Largest joint step (rad, or m for the slider) between checked states.
  double check_resolution = 0.01;
  /// Shorten the path: greedy vertex skipping, then random shortcuts.
  bool simplify = true;
  int simplify_attempts = 100;
  /// State sampling and shortcuts draw from fvp::Rng(seed).
  std::uint64_t seed = 0;
  /// For planToPose.
  IkOptions ik;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void PlanOptions::validate() const {
  requireOption("PlanOptions", "time_limit", time_limit, Range::positive(3600));
  requireOption("PlanOptions", "check_resolution", check_resolution, Range::closed(1e-5, 1));
  requireOption("PlanOptions", "simplify_attempts", simplify_attempts, Range::closed(0, 1000000));
  ik.validate();
}

enum class PlanStatus {
  Ok,
  StartInvalid,     // start outside the joint limits or in collision
  GoalInvalid,      // joint goal outside the limits
  GoalUnreachable,  // no IK solution for the pose
  GoalInCollision,  // joint goal, or every IK solution, in collision
  NoPath,           // no path within the time limit
};
const char* toString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::NoPath;
  std::string reason;     // one line, empty when ok
  Trajectory trajectory;  // empty unless ok
  JointVector goal = JointVector::Zero();
  double planning_seconds = 0.0;  // wall time spent, IK included
  bool ok() const { return status == PlanStatus::Ok; }
  /// Execution time of the trajectory, seconds (0 unless ok).
  double duration() const { return trajectory.duration(); }
};

class MotionPlanner {
 public:
  /// Copies `checker` (with its environment); keeps a reference to its model.
  /// Builds the joint space and its OMPL validity check once, for every plan.
  explicit MotionPlanner(const CollisionChecker& checker);
  ~MotionPlanner();
  MotionPlanner(MotionPlanner&&) noexcept;

  /// The checker in use, e.g. to give it a new environment between plans.
  CollisionChecker& checker();
  const CollisionChecker& checker() const;
  /// The camera IK used by planToPose (e.g. for reachability tests of viewpoints).
  const InverseKinematics& ik() const { return ik_; }

  /// One plan at a time: concurrent calls on one planner wait for each other.
  PlanResult plan(const JointVector& start, const JointVector& goal,
                  const PlanOptions& options = {}) const;
  /// IK (slider search, nearest collision-free solution) then plan.
  PlanResult planToPose(const JointVector& start, const Pose& camera_goal,
                        const PlanOptions& options = {}) const;

  /// True when every state along the straight segments of `path`, at steps of
  /// at most `resolution` per joint, is within limits and collision-free.
  bool pathValid(const std::vector<JointVector>& path, double resolution) const;
  /// Shortens a valid path: keeps it valid at `resolution`, never longer in
  /// travel time (greedy vertex skipping, then random shortcuts from `rng`).
  std::vector<JointVector> shortcut(std::vector<JointVector> path, double resolution, int attempts,
                                    Rng& rng) const;

 private:
  struct Ompl;  // OMPL stays out of this header
  std::unique_ptr<Ompl> ompl_;
  InverseKinematics ik_;
  /// OMPL's search from `start` to `goal`; empty when it found no path in time.
  std::vector<JointVector> search(const JointVector& start, const JointVector& goal,
                                  const PlanOptions& options) const;
};

}  // namespace fvp
