planner: rvp-lr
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
views: 48
candidates: 6136
attempts: 48
budget_used_s: 118.33693690113374
wall_s: 83.185725672000004
stop_reason: budget
initial_unknown_m3: 0.00091100000000000003
final_unknown_m3: 0
