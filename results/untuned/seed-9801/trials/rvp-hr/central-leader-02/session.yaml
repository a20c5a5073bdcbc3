planner: rvp-hr
seed: 5716760760771895842
budget_s: 120
compute_time: measured
capture_latency_s: 10.5
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.009436749999999999
    y: -1.3408724999999999
    z: 0.58341699999999985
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
candidates: 895
attempts: 7
budget_used_s: 108.51423809478563
wall_s: 21.517056846999999
stop_reason: budget
initial_unknown_m3: 0.00090533700000000009
final_unknown_m3: 7.7841000000000016e-05
