planner: fvp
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
views: 65
candidates: 8309
attempts: 64
budget_used_s: 120.29458139055743
wall_s: 100.278750597
stop_reason: budget
initial_unknown_m3: 0.00090450000000000003
final_unknown_m3: 0.00018875700000000001
