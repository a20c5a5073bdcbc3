planner: rvp-lr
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
views: 43
candidates: 5499
attempts: 45
budget_used_s: 119.62754490460398
wall_s: 66.158423142999993
stop_reason: budget
initial_unknown_m3: 0.00091
final_unknown_m3: 0
