planner: nag-fvp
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
views: 45
candidates: 5714
attempts: 45
budget_used_s: 118.06845849430147
wall_s: 80.809489391
stop_reason: budget
initial_unknown_m3: 0.00090450000000000003
final_unknown_m3: 8.4293999999999989e-05
