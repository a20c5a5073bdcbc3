planner: fvp
seed: 3469934222363986097
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.03025425
    y: -1.30061125
    z: 1.0770955
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 54
candidates: 7511
attempts: 54
budget_used_s: 118.90672534100185
wall_s: 87.825177191999998
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 2.0304000000000001e-05
