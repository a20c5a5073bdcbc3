planner: fvp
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
views: 65
candidates: 8309
attempts: 65
budget_used_s: 119.56503028229623
wall_s: 109.767842354
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 0.00013240800000000001
