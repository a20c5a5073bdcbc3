planner: eds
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
views: 44
candidates: 1130
attempts: 47
budget_used_s: 119.82668539963805
wall_s: 55.325778749000001
stop_reason: budget
initial_unknown_m3: 0.00067586400000000009
final_unknown_m3: 8.3537999999999999e-05
