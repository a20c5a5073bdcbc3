planner: fvp
seed: 2008188976631040975
budget_s: 120
compute_time: measured
capture_latency_s: 10.5
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.097606200000000004
    y: -1.154606
    z: 1.3433639999999998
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
candidates: 1152
attempts: 9
budget_used_s: 109.32309234474589
wall_s: 9.1437325339999997
stop_reason: budget
initial_unknown_m3: 0.00076445100000000008
final_unknown_m3: 0.000208521
