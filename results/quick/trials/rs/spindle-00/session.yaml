planner: rs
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
views: 47
candidates: 750
attempts: 48
budget_used_s: 118.99280109575241
wall_s: 46.744139830000002
stop_reason: budget
initial_unknown_m3: 0.00090444600000000016
final_unknown_m3: 1.9089e-05
