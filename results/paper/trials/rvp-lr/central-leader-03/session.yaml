planner: rvp-lr
seed: 1852416304627502498
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.63596200000000003
    y: -1.2459886666666666
    z: 0.96842333333333352
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 47
candidates: 6009
attempts: 49
budget_used_s: 119.73081347253887
wall_s: 84.635009193000002
stop_reason: budget
initial_unknown_m3: 0.00091799999999999998
final_unknown_m3: 0
