planner: rvp-hr
seed: 8321478774851959502
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.48292216666666671
    y: -1.2326526666666666
    z: 1.1492151666666666
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 25
candidates: 3197
attempts: 24
budget_used_s: 123.28910504569224
wall_s: 114.417955861
stop_reason: budget
initial_unknown_m3: 0.00069338700000000006
final_unknown_m3: 8.2349999999999999e-06
