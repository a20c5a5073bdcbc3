planner: sm-fvp-hr
seed: 5345325737447236541
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.33453666666666665
    y: -1.1756186666666666
    z: 0.81469933333333344
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 32
candidates: 4092
attempts: 31
budget_used_s: 122.15185548920796
wall_s: 245.728863934
stop_reason: budget
initial_unknown_m3: 0.00090471600000000007
final_unknown_m3: 0.00027124200000000004
