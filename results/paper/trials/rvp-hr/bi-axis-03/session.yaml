planner: rvp-hr
seed: 1862045248003229222
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.36312183333333331
    y: -1.00979
    z: 0.78977750000000002
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 23
candidates: 2937
attempts: 23
budget_used_s: 118.20453676602574
wall_s: 124.343257349
stop_reason: budget
initial_unknown_m3: 0.00090504000000000008
final_unknown_m3: 7.2548999999999999e-05
