planner: rvp-hr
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
views: 22
candidates: 2813
attempts: 21
budget_used_s: 124.10636303402497
wall_s: 132.90384608299999
stop_reason: budget
initial_unknown_m3: 0.00090471600000000007
final_unknown_m3: 2.7459000000000006e-05
