planner: sm-fvp-hr
seed: 1372709516181876311
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.41352200000000006
    y: -1.4430573999999998
    z: 0.64305920000000005
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 26
candidates: 3680
attempts: 25
budget_used_s: 122.68544516800149
wall_s: 119.575753565
stop_reason: budget
initial_unknown_m3: 0.00090471600000000007
final_unknown_m3: 4.3740000000000005e-05
