planner: sm-fvp-lr
seed: 6840830462083106821
budget_s: 120
compute_time: measured
capture_latency_s: 10.5
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.20333725
    y: -1.0381899999999999
    z: 1.2023044999999999
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
joint_limits:
  file: data/robots/joint_limits.yaml
  timed_at:
    slider_joint:
      max_velocity: 0.14999999999999999
      max_acceleration: 0.5
    shoulder_pan_joint:
      max_velocity: 1.1000000000000001
      max_acceleration: 0.25
    shoulder_lift_joint:
      max_velocity: 1.1000000000000001
      max_acceleration: 0.25
    elbow_joint:
      max_velocity: 1.1000000000000001
      max_acceleration: 0.25
    wrist_1_joint:
      max_velocity: 1.1000000000000001
      max_acceleration: 0.25
    wrist_2_joint:
      max_velocity: 1.1000000000000001
      max_acceleration: 0.25
    wrist_3_joint:
      max_velocity: 1.1000000000000001
      max_acceleration: 0.25
views: 9
candidates: 807
attempts: 9
budget_used_s: 111.89264439415516
wall_s: 10.41520178
stop_reason: budget
initial_unknown_m3: 0.00091799999999999998
final_unknown_m3: 0.00033500000000000001
