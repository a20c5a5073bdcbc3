planner: sm-fvp-lr
seed: 7800536042053774632
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.34951720000000003
    y: -1.2493095999999999
    z: 1.0387373999999998
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 51
candidates: 4075
attempts: 52
budget_used_s: 119.81091125358695
wall_s: 68.960455009
stop_reason: budget
initial_unknown_m3: 0.00089999999999999998
final_unknown_m3: 0
