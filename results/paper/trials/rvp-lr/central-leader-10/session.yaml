planner: rvp-lr
seed: 8098545576967083150
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.163243
    y: -1.1343466666666666
    z: 0.66238966666666665
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 45
candidates: 5752
attempts: 47
budget_used_s: 119.58842386407657
wall_s: 74.034079864000006
stop_reason: budget
initial_unknown_m3: 0.00090400000000000007
final_unknown_m3: 0
