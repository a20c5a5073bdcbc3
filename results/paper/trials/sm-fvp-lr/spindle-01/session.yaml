planner: sm-fvp-lr
seed: 7518864802646303119
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.39870299999999997
    y: -1.1670373333333333
    z: 0.85339349999999992
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 47
candidates: 5512
attempts: 49
budget_used_s: 119.90710964179425
wall_s: 77.890603431000002
stop_reason: budget
initial_unknown_m3: 0.00090600000000000001
final_unknown_m3: 0
