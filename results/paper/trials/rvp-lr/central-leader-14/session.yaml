planner: rvp-lr
seed: 6977936350237616837
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.29341499999999998
    y: -1.6168994999999999
    z: 0.72684074999999992
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 48
candidates: 6139
attempts: 48
budget_used_s: 120.28049809251668
wall_s: 79.070092564000007
stop_reason: budget
initial_unknown_m3: 0.00089900000000000006
final_unknown_m3: 2.0000000000000003e-06
