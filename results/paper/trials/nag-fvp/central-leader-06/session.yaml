planner: nag-fvp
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
views: 46
candidates: 5876
attempts: 46
budget_used_s: 117.43328075583111
wall_s: 76.843928028999997
stop_reason: budget
initial_unknown_m3: 0.0008861940000000002
final_unknown_m3: 2.2113e-05
