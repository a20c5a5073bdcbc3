planner: eds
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
views: 45
candidates: 1125
attempts: 48
budget_used_s: 115.51199266010124
wall_s: 87.775899803000001
stop_reason: exhausted
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 8.8830000000000012e-06
