planner: rvp-hr
seed: 8098545576967083150
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.163243
    y: -1.1343466666666666
    z: 0.66238966666666665
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 24
candidates: 3068
attempts: 27
budget_used_s: 124.07230186718667
wall_s: 120.853446913
stop_reason: budget
initial_unknown_m3: 0.00090536399999999997
final_unknown_m3: 5.4027000000000003e-05
