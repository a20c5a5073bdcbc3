planner: fvp
seed: 3130681422306503102
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.13549333333333333
    y: -1.1824661666666667
    z: 0.993062
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 63
candidates: 8053
attempts: 63
budget_used_s: 118.8724495738747
wall_s: 92.120030123999996
stop_reason: budget
initial_unknown_m3: 0.00071023500000000003
final_unknown_m3: 0.00024275700000000002
