#pragma once
// Where the simulated robot stands. The scene's robot side is y < 0 (see
// fvp/sim/scene.hpp): the target cluster sits on the -y face of the canopy.
// The slider rail is placed horizontally, perpendicular to the robot side
// (along world x for the default side -y), with the UR5's base `standoff`
// metres from the target cluster horizontally and `height_offset` metres
// relative to the cluster's height, on a platform (the root link is exempt
// from the ground plane).
//
// The defaults put the camera's 0.3-0.5 m views around the cluster inside
// the UR5's 0.85 m reach with the slider's +-0.5 m travel to spare: in a
// 120 s FVP session on the default scene (fvp-sim-scene defaults) the camera
// stayed 0.58-0.75 m (horizontally) from the rail centre and -0.18..+0.15 m
// from the arm base height, and every chosen viewpoint was reached on the
// first IK + motion-planning attempt.

#include <Eigen/Core>
#include <fvp/core/pose.hpp>
#include <fvp/robot/robot_model.hpp>

namespace fvp {

struct RobotPlacement {
  double standoff = 0.95;        // target to arm base axis, horizontally, metres
  double height_offset = -0.15;  // arm base height minus target height, metres
};

/// world <- slider base (the model's root link) for a robot facing `target`
/// from the horizontal direction `robot_side` (from the target toward the
/// robot; its vertical part is ignored).
Pose robotBasePose(const RobotModel& model, const Eigen::Vector3d& target,
                   const Eigen::Vector3d& robot_side, const RobotPlacement& placement = {});

}  // namespace fvp
