planner: nag-fvp
seed: 1852416304627502498
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.63596200000000003
    y: -1.2459886666666666
    z: 0.96842333333333352
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 45
candidates: 5752
attempts: 45
budget_used_s: 119.93784637817922
wall_s: 90.460108305999995
stop_reason: budget
initial_unknown_m3: 0.00090582300000000004
final_unknown_m3: 7.0740000000000012e-06
