planner: rvp-hr
seed: 3026588860093715364
budget_s: 120
compute_time: measured
capture_latency_s: 10.5
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.22407874999999999
    y: -1.0742102499999999
    z: 1.2781257500000001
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
candidates: 896
attempts: 7
budget_used_s: 110.6768230380531
wall_s: 20.867786590000001
stop_reason: budget
initial_unknown_m3: 0.00090433799999999997
final_unknown_m3: 0.00023949
