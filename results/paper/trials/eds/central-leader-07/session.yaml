planner: eds
seed: 6570785947243096854
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.54726033333333335
    y: -1.2610625
    z: 0.69981366666666667
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 43
candidates: 1128
attempts: 46
budget_used_s: 118.80934325878641
wall_s: 57.395583367999997
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 2.7539999999999998e-06
