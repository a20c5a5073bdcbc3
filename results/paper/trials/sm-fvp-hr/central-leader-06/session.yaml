planner: sm-fvp-hr
seed: 3139558999532161937
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.58949549999999995
    y: -1.141756
    z: 0.74657299999999993
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 33
candidates: 4473
attempts: 32
budget_used_s: 120.02805150997166
wall_s: 123.90842300200001
stop_reason: budget
initial_unknown_m3: 0.0008861940000000002
final_unknown_m3: 0.00011874600000000002
