planner: nag-fvp
seed: 4695352518291380930
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.13471550000000002
    y: -1.2117019999999998
    z: 0.89998725000000002
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 44
candidates: 5619
attempts: 44
budget_used_s: 120.10621445999821
wall_s: 83.540159520000003
stop_reason: budget
initial_unknown_m3: 0.00090433799999999997
final_unknown_m3: 1.1421000000000001e-05
