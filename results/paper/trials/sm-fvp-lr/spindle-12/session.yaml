planner: sm-fvp-lr
seed: 5905142305427037086
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.38233866666666666
    y: -1.2208583333333334
    z: 0.74894100000000008
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 62
candidates: 4474
attempts: 62
budget_used_s: 119.98521168034424
wall_s: 89.746205930000002
stop_reason: budget
initial_unknown_m3: 0.00067100000000000005
final_unknown_m3: 3.1000000000000001e-05
