planner: sm-fvp-lr
seed: 8601661400131719491
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.12408074999999999
    y: -1.1478062499999999
    z: 0.8483425
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 70
candidates: 7951
attempts: 70
budget_used_s: 119.95229020378255
wall_s: 86.331453584000002
stop_reason: budget
initial_unknown_m3: 0.00091600000000000004
final_unknown_m3: 8.0000000000000013e-06
