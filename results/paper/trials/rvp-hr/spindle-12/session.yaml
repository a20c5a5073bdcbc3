planner: rvp-hr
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
views: 25
candidates: 3195
attempts: 24
budget_used_s: 121.83549363261831
wall_s: 112.94766934800001
stop_reason: budget
initial_unknown_m3: 0.00067324500000000016
final_unknown_m3: 6.1209000000000003e-05
