planner: eds
seed: 1217373689016853474
budget_s: 120
compute_time: measured
capture_latency_s: 10.5
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.12854383333333333
    y: -0.99296566666666664
    z: 0.82316916666666673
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
views: 7
candidates: 21
attempts: 6
budget_used_s: 99.70888852538171
wall_s: 6.93729057
stop_reason: exhausted
initial_unknown_m3: 0.00090433799999999997
final_unknown_m3: 0.00021192300000000004
