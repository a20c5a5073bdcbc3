planner: nag-fvp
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
views: 47
candidates: 5925
attempts: 47
budget_used_s: 118.63968081135411
wall_s: 79.511370869000004
stop_reason: budget
initial_unknown_m3: 0.00090533700000000009
final_unknown_m3: 1.0611000000000001e-05
