planner: sm-fvp-hr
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
views: 35
candidates: 4729
attempts: 34
budget_used_s: 122.30308527003911
wall_s: 120.733607445
stop_reason: budget
initial_unknown_m3: 0.00090533700000000009
final_unknown_m3: 0.000173907
