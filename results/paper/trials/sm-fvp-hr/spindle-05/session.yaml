planner: sm-fvp-hr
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
views: 33
candidates: 4221
attempts: 32
budget_used_s: 122.34992097504913
wall_s: 140.455790761
stop_reason: budget
initial_unknown_m3: 0.00090468900000000008
final_unknown_m3: 0.00024904800000000003
