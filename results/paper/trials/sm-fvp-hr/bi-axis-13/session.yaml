planner: sm-fvp-hr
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
views: 34
candidates: 4346
attempts: 34
budget_used_s: 118.62190957471297
wall_s: 116.295038593
stop_reason: budget
initial_unknown_m3: 0.00090450000000000003
final_unknown_m3: 0.00021978000000000001
