planner: rvp-hr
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
views: 23
candidates: 2936
attempts: 23
budget_used_s: 121.4510462970072
wall_s: 112.929962471
stop_reason: budget
initial_unknown_m3: 0.00090552600000000003
final_unknown_m3: 4.0877999999999997e-05
