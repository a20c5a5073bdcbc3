planner: rvp-lr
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
views: 47
candidates: 6005
attempts: 47
budget_used_s: 120.35871131934789
wall_s: 82.411882965999993
stop_reason: budget
initial_unknown_m3: 0.00089700000000000001
final_unknown_m3: 0
