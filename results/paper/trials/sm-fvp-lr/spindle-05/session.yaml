planner: sm-fvp-lr
seed: 1745612102576873999
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.029800199999999999
    y: -1.1350992
    z: 0.76699739999999994
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 47
candidates: 5692
attempts: 46
budget_used_s: 120.24536557554967
wall_s: 79.065787239000002
stop_reason: budget
initial_unknown_m3: 0.00089800000000000004
final_unknown_m3: 0
