planner: sm-fvp-lr
seed: 3139558999532161937
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.58949549999999995
    y: -1.141756
    z: 0.74657299999999993
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 52
candidates: 3276
attempts: 52
budget_used_s: 118.49452833521634
wall_s: 78.224501977000003
stop_reason: budget
initial_unknown_m3: 0.00088499999999999994
final_unknown_m3: 2.0000000000000003e-06
