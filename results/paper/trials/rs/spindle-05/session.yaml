planner: rs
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
views: 49
candidates: 783
attempts: 52
budget_used_s: 119.6727017699837
wall_s: 75.101779082999997
stop_reason: budget
initial_unknown_m3: 0.00090468900000000008
final_unknown_m3: 1.2528000000000003e-05
