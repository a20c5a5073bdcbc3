joint_limits:
  ? {a: 1}
  : {has_velocity_limits: true, max_velocity: 1, has_acceleration_limits: true, max_acceleration: 1}
