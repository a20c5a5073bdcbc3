planner: sm-fvp-lr
seed: 4147164139225707111
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.024291333333333331
    y: -1.1416469999999999
    z: 1.4104619999999999
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 52
candidates: 5359
attempts: 52
budget_used_s: 119.94540222042163
wall_s: 76.889729657000004
stop_reason: budget
initial_unknown_m3: 0.00089700000000000001
final_unknown_m3: 0
