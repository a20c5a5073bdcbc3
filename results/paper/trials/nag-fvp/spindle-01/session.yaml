planner: nag-fvp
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
views: 44
candidates: 5622
attempts: 44
budget_used_s: 119.49786237271776
wall_s: 78.779490308000007
stop_reason: budget
initial_unknown_m3: 0.00090471600000000007
final_unknown_m3: 2.8890000000000002e-06
