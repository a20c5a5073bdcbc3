planner: rvp-hr
seed: 3139558999532161937
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.58949549999999995
    y: -1.141756
    z: 0.74657299999999993
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 23
candidates: 2940
attempts: 24
budget_used_s: 121.89734353101923
wall_s: 117.969745127
stop_reason: budget
initial_unknown_m3: 0.00090485100000000014
final_unknown_m3: 4.7601e-05
