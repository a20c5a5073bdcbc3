#pragma once
// Closed-form inverse kinematics of the UR5 arm (standard DH of the CB3,
// docs/design.md#robot). This is the one place where kinematics are not read
// from the URDF; Ur5Geometry::verify checks that a loaded model agrees with it.

#include <fvp/core/pose.hpp>
#include <fvp/robot/joints.hpp>
#include <vector>

namespace fvp {

class RobotModel;

/// Standard DH parameters of the UR5 (metres); alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
struct Ur5Geometry {
  double d1 = 0.089159;
  double a2 = -0.425;
  double a3 = -0.39225;
  double d4 = 0.10915;
  double d5 = 0.09465;
  double d6 = 0.0823;

  /// Throws fvp::Error(model.source(), ...) unless the model's arm base to
  /// flange chain equals this DH chain (to 1e-9 m and 1e-9 rad at a set of
  /// test configurations), with the six revolute joints in DH order.
  void verify(const RobotModel& model) const;
};

/// DH frame 0 <- DH frame 6 (arm base <- flange).
Pose ur5ForwardKinematics(const ArmJoints& q, const Ur5Geometry& geometry = {});

/// All solutions (up to 8: shoulder left/right x wrist up/down x elbow up/down)
/// for arm base <- flange `target`, each angle in (-pi, pi]. Unreachable poses
/// give none. At a wrist singularity (sin q5 = 0) q6 is set to `q6_hint`
/// (the joints q4 and q6 are then coupled and q6 is free).
std::vector<ArmJoints> ur5InverseKinematics(const Pose& target, const Ur5Geometry& geometry = {},
                                            double q6_hint = 0.0);

}  // namespace fvp
