planner: rs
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
views: 51
candidates: 816
attempts: 52
budget_used_s: 118.87841859695585
wall_s: 59.426165750999999
stop_reason: budget
initial_unknown_m3: 0.0008861940000000002
final_unknown_m3: 2.3165999999999998e-05
