planner: rvp-lr
seed: 1719886954341671288
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.26019100000000001
    y: -1.0918782499999999
    z: 1.0795300000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 46
candidates: 5879
attempts: 46
budget_used_s: 117.77546303499091
wall_s: 71.028024207000001
stop_reason: budget
initial_unknown_m3: 0.00091500000000000012
final_unknown_m3: 1.6000000000000003e-05
