planner: sm-fvp-lr
seed: 220516413303295762
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.16048899999999999
    y: -0.97056049999999994
    z: 0.7666710000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 57
candidates: 6506
attempts: 57
budget_used_s: 119.69086154092473
wall_s: 86.463463321999996
stop_reason: budget
initial_unknown_m3: 0.0009050000000000001
final_unknown_m3: 0
