planner: rs
seed: 1129064980961217034
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.28125233333333327
    y: -1.0643469999999999
    z: 1.2364673333333334
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 50
candidates: 800
attempts: 52
budget_used_s: 117.77801121021822
wall_s: 54.302242972999998
stop_reason: budget
initial_unknown_m3: 0.00090450000000000003
final_unknown_m3: 6.0426e-05
