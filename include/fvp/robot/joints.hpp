#pragma once
// Joint-space types of the robot: a linear slider followed by the six UR5 joints.

#include <Eigen/Core>

namespace fvp {

/// Degrees of freedom: slider (metres) then shoulder_pan, shoulder_lift, elbow,
/// wrist_1, wrist_2, wrist_3 (radians), in kinematic-chain order.
constexpr int kRobotDof = 7;
using JointVector = Eigen::Matrix<double, kRobotDof, 1>;

/// The six UR5 arm joints (radians), without the slider.
using ArmJoints = Eigen::Matrix<double, 6, 1>;

/// Travel time between two configurations if every joint moves at its speed
/// limit, seconds: max_j |a_j - b_j| / max_velocity_j. The "nearest" solution
/// of the IK is the one with the smallest such time.
inline double travelTime(const JointVector& a, const JointVector& b,
                         const JointVector& max_velocity) {
  return ((a - b).cwiseAbs().cwiseQuotient(max_velocity)).maxCoeff();
}

}  // namespace fvp
