planner: eds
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
views: 45
candidates: 1131
attempts: 48
budget_used_s: 119.18808546653702
wall_s: 61.093128426
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 6.1235999999999994e-05
