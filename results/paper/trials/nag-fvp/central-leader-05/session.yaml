planner: nag-fvp
seed: 7540714934284179190
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.20241659999999997
    y: -1.0827191999999999
    z: 1.0306873999999999
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 43
candidates: 5500
attempts: 43
budget_used_s: 117.87851454196345
wall_s: 83.715299309000002
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 5.7969e-05
