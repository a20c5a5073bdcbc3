planner: rvp-hr
seed: 3614861328350280220
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.52277800000000008
    y: -1.0603543333333332
    z: 1.1190796666666667
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 22
candidates: 2812
attempts: 24
budget_used_s: 118.21955078615926
wall_s: 110.93152609800001
stop_reason: budget
initial_unknown_m3: 0.00090509400000000006
final_unknown_m3: 1.0421999999999999e-05
