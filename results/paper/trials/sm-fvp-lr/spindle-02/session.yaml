planner: sm-fvp-lr
seed: 1020319545239530389
budget_s: 240
compute_time: measured
capture_latency_s: 10.5
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.11023366666666667
    y: -1.3618239999999999
    z: 0.631606
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
joint_limits:
  file: share/fvp/robots/joint_limits.yaml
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
views: 19
candidates: 1536
attempts: 19
budget_used_s: 233.13970154855795
wall_s: 24.928782132999999
stop_reason: budget
initial_unknown_m3: 0.00090600000000000001
final_unknown_m3: 0.00010300000000000001
