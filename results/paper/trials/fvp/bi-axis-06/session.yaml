planner: fvp
seed: 8312933716631752872
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.21641779999999997
    y: -1.1033827999999999
    z: 0.92498819999999993
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 50
candidates: 8198
attempts: 50
budget_used_s: 118.12642904046066
wall_s: 89.771534614000004
stop_reason: budget
initial_unknown_m3: 0.00090409500000000005
final_unknown_m3: 5.9399999999999999e-06
