#pragma once
// How long the robot takes to reach a camera pose, estimated without motion
// planning: the synchronised trapezoidal move (fvp/robot/trajectory.hpp) at
// the joint limits, straight in joint space from the current joints to the
// nearest IK solution. Collisions are not checked, so a detour that OMPL
// later finds costs more than this; the planner only ranks with it.

#include <fvp/core/pose.hpp>
#include <fvp/robot/inverse_kinematics.hpp>
#include <fvp/robot/trajectory.hpp>
#include <limits>
#include <vector>

namespace fvp {

/// Seconds from `current` to the nearest IK solution of `camera`; infinity
/// when it has none.
inline double estimatedMoveSeconds(const InverseKinematics& ik, const JointVector& current,
                                   const Pose& camera, int slider_samples = 21) {
  IkOptions options;
  options.check_collisions = false;
  options.slider_samples = slider_samples;
  const std::vector<JointVector> solutions = ik.solveAll(camera, current, options);
  if (solutions.empty()) return std::numeric_limits<double>::infinity();
  const RobotModel& model = ik.model();
  return Trajectory::fromPath({current, solutions.front()}, model.velocityLimits(),
                              model.accelerationLimits())
      .duration();
}

}  // namespace fvp
