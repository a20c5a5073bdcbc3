planner: sm-fvp-lr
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
views: 48
candidates: 5124
attempts: 48
budget_used_s: 118.03876018042347
wall_s: 71.370571417999997
stop_reason: budget
initial_unknown_m3: 0.00071599999999999995
final_unknown_m3: 0
