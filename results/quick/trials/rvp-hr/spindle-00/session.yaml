planner: rvp-hr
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
views: 25
candidates: 3195
attempts: 25
budget_used_s: 120.67370766177341
wall_s: 102.96372451400001
stop_reason: budget
initial_unknown_m3: 0.00090447300000000004
final_unknown_m3: 1.1043000000000001e-05
