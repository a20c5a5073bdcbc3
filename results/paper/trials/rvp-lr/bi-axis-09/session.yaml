planner: rvp-lr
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
views: 46
candidates: 5876
attempts: 47
budget_used_s: 118.27377416780351
wall_s: 80.308771097000005
stop_reason: budget
initial_unknown_m3: 0.000901
final_unknown_m3: 0
