planner: nag-fvp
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
views: 40
candidates: 5115
attempts: 41
budget_used_s: 118.72707180449849
wall_s: 70.333292114000002
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 1.0854e-05
