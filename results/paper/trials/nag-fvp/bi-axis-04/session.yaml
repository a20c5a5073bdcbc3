planner: nag-fvp
seed: 8219887152034293994
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.28547519999999998
    y: -1.0124374
    z: 0.86792720000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 44
candidates: 5618
attempts: 46
budget_used_s: 118.2758077564887
wall_s: 82.750935742999999
stop_reason: budget
initial_unknown_m3: 0.00090466199999999998
final_unknown_m3: 1.647e-05
