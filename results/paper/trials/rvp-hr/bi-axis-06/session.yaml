planner: rvp-hr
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
views: 22
candidates: 2810
attempts: 25
budget_used_s: 118.95979280506725
wall_s: 112.997809831
stop_reason: budget
initial_unknown_m3: 0.00090433799999999997
final_unknown_m3: 1.4364000000000002e-05
