planner: sm-fvp-lr
seed: 3412206170545089333
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.030171
    y: -1.0280251666666667
    z: 1.1892041666666668
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 63
candidates: 9695
attempts: 63
budget_used_s: 119.90581323748683
wall_s: 109.687993901
stop_reason: budget
initial_unknown_m3: 0.00091200000000000016
final_unknown_m3: 5.6000000000000006e-05
