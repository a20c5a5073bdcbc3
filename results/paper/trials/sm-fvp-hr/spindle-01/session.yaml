planner: sm-fvp-hr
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
views: 33
candidates: 4220
attempts: 32
budget_used_s: 121.13614543943071
wall_s: 116.895801914
stop_reason: budget
initial_unknown_m3: 0.00090471600000000007
final_unknown_m3: 8.0406000000000016e-05
