#pragma once
// Joint velocity and acceleration limits in MoveIt's joint_limits.yaml format,
// the file a MoveIt configuration package keeps beside its URDF:
//
//   default_velocity_scaling_factor: 1.0
//   default_acceleration_scaling_factor: 1.0
//   joint_limits:
//     shoulder_pan_joint:
//       has_velocity_limits: true
//       max_velocity: 1.1
//       has_acceleration_limits: true
//       max_acceleration: 0.25
//
// Trajectories are timed at max_velocity x velocity scaling and
// max_acceleration x acceleration scaling. A joint whose has_velocity_limits
// is false keeps its URDF velocity; every joint needs an acceleration limit
// (URDF has none, and a trapezoidal profile cannot be timed without one).

#include <filesystem>
#include <fvp/robot/robot_model.hpp>
#include <map>
#include <optional>
#include <string>

namespace fvp {

struct JointLimit {
  std::optional<double> max_velocity;  // m/s or rad/s; none: the URDF's
  double max_acceleration = 0.0;       // m/s^2 or rad/s^2
};

struct JointLimits {
  std::map<std::string, JointLimit> joints;
  double velocity_scaling = 1.0;      // in (0, 1]
  double acceleration_scaling = 1.0;  // in (0, 1]
  std::filesystem::path source;       // the file read, for records and errors

  /// Reads a joint_limits.yaml. fvp::Error naming the file and the key for a
  /// missing or non-positive limit, or a scaling outside (0, 1].
  static JointLimits load(const std::filesystem::path& file);
  /// The same from YAML text; `what` names it in errors.
  static JointLimits parse(const std::string& yaml, const std::filesystem::path& what);

  /// Sets every actuated joint of `model` to these limits (scaled). fvp::Error
  /// naming the file and the key when a joint of the model is not in the file.
  void applyTo(RobotModel& model) const;
};

/// The joint_limits.yaml beside `urdf`, as MoveIt lays a robot's files out.
std::filesystem::path jointLimitsBeside(const std::filesystem::path& urdf);

}  // namespace fvp
