planner: rvp-lr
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
views: 46
candidates: 5798
attempts: 49
budget_used_s: 120.1924264703316
wall_s: 77.296015847000007
stop_reason: budget
initial_unknown_m3: 0.000669
final_unknown_m3: 7.0000000000000007e-06
