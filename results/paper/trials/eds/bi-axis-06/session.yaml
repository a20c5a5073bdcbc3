planner: eds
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
views: 43
candidates: 1128
attempts: 46
budget_used_s: 118.72439362458591
wall_s: 56.040010482
stop_reason: budget
initial_unknown_m3: 0.00090409500000000005
final_unknown_m3: 8.8019999999999998e-06
