planner: sm-fvp-lr
seed: 7734211574279168634
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.13238880000000003
    y: -1.0753956
    z: 0.69800359999999995
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 56
candidates: 5697
attempts: 56
budget_used_s: 117.91287891413376
wall_s: 122.865989132
stop_reason: budget
initial_unknown_m3: 0.00091200000000000016
final_unknown_m3: 0
