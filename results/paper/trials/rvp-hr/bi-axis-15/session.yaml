planner: rvp-hr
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
views: 23
candidates: 2937
attempts: 22
budget_used_s: 122.62818209934085
wall_s: 119.408869619
stop_reason: budget
initial_unknown_m3: 0.00090444600000000016
final_unknown_m3: 0.00019223999999999999
