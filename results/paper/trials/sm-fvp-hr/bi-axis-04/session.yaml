planner: sm-fvp-hr
seed: 8219887152034293994
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.28547519999999998
    y: -1.0124374
    z: 0.86792720000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 31
candidates: 4092
attempts: 30
budget_used_s: 122.02886780727079
wall_s: 124.37361360200001
stop_reason: budget
initial_unknown_m3: 0.00090466199999999998
final_unknown_m3: 0.000115506
