planner: fvp
seed: 1944457000479005428
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.027576666666666666
    y: -1.1204393333333333
    z: 1.1601800000000002
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 68
candidates: 9975
attempts: 68
budget_used_s: 119.7015918565799
wall_s: 122.00368763500001
stop_reason: budget
initial_unknown_m3: 0.00090450000000000003
final_unknown_m3: 0.00019113300000000001
