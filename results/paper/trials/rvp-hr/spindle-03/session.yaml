planner: rvp-hr
seed: 4147164139225707111
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.024291333333333331
    y: -1.1416469999999999
    z: 1.4104619999999999
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 23
candidates: 2939
attempts: 24
budget_used_s: 122.15787263198661
wall_s: 115.954434556
stop_reason: budget
initial_unknown_m3: 0.00090490500000000001
final_unknown_m3: 1.9521000000000002e-05
