# The default limits: those of the paper author's own UR5 MoveIt configuration
# (every UR5 joint 1.1 rad/s and 0.25 rad/s^2; the linear slider 0.15 m/s and 0.5 m/s^2).
# MoveIt's joint_limits.yaml format; read by fvp::JointLimits.
default_velocity_scaling_factor: 1.0
default_acceleration_scaling_factor: 1.0
joint_limits:
  slider_joint:
    has_velocity_limits: true
    max_velocity: 0.15
    has_acceleration_limits: true
    max_acceleration: 0.5
  shoulder_pan_joint:
    has_velocity_limits: true
    max_velocity: 1.1
    has_acceleration_limits: true
    max_acceleration: 0.25
  shoulder_lift_joint:
    has_velocity_limits: true
    max_velocity: 1.1
    has_acceleration_limits: true
    max_acceleration: 0.25
  elbow_joint:
    has_velocity_limits: true
    max_velocity: 1.1
    has_acceleration_limits: true
    max_acceleration: 0.25
  wrist_1_joint:
    has_velocity_limits: true
    max_velocity: 1.1
    has_acceleration_limits: true
    max_acceleration: 0.25
  wrist_2_joint:
    has_velocity_limits: true
    max_velocity: 1.1
    has_acceleration_limits: true
    max_acceleration: 0.25
  wrist_3_joint:
    has_velocity_limits: true
    max_velocity: 1.1
    has_acceleration_limits: true
    max_acceleration: 0.25
