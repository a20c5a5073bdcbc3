planner: rvp-lr
seed: 4940547877838082896
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.55974700000000011
    y: -1.1230553333333333
    z: 0.99273133333333352
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 46
candidates: 5718
attempts: 47
budget_used_s: 119.65316693999573
wall_s: 79.061646555999999
stop_reason: budget
initial_unknown_m3: 0.0009050000000000001
final_unknown_m3: 0
