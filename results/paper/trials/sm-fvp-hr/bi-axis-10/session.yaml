planner: sm-fvp-hr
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
views: 34
candidates: 4346
attempts: 33
budget_used_s: 121.06551796751083
wall_s: 119.013561143
stop_reason: budget
initial_unknown_m3: 0.00090441899999999995
final_unknown_m3: 0.00019618200000000004
