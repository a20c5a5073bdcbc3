planner: sm-fvp-lr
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
views: 63
candidates: 6867
attempts: 63
budget_used_s: 119.48475242264806
wall_s: 93.899819324999996
stop_reason: budget
initial_unknown_m3: 0.0009140000000000001
final_unknown_m3: 2.2000000000000003e-05
