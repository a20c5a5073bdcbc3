planner: sm-fvp-lr
seed: 8321478774851959502
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.48292216666666671
    y: -1.2326526666666666
    z: 1.1492151666666666
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 62
candidates: 6007
attempts: 62
budget_used_s: 118.91650243657625
wall_s: 81.137025883000007
stop_reason: budget
initial_unknown_m3: 0.00069500000000000009
final_unknown_m3: 1.0000000000000002e-06
