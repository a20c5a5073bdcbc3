planner: sm-fvp-hr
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
views: 32
candidates: 4089
attempts: 31
budget_used_s: 121.46977820161266
wall_s: 122.990615765
stop_reason: budget
initial_unknown_m3: 0.00090487800000000002
final_unknown_m3: 0.00025984800000000002
