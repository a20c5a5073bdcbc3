planner: eds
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
views: 45
candidates: 1131
attempts: 48
budget_used_s: 119.47187687441414
wall_s: 59.614283641
stop_reason: budget
initial_unknown_m3: 0.00090441899999999995
final_unknown_m3: 5.8968000000000009e-05
