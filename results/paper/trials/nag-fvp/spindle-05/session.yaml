planner: nag-fvp
seed: 1745612102576873999
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.029800199999999999
    y: -1.1350992
    z: 0.76699739999999994
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 45
candidates: 5748
attempts: 45
budget_used_s: 118.50425585637564
wall_s: 83.090574228999998
stop_reason: budget
initial_unknown_m3: 0.00090468900000000008
final_unknown_m3: 7.9920000000000007e-06
