planner: sm-fvp-lr
seed: 7870404698847768822
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.073413666666666669
    y: -1.2068300000000001
    z: 1.2140066666666667
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 55
candidates: 7969
attempts: 55
budget_used_s: 119.76768664583248
wall_s: 94.822931088000004
stop_reason: budget
initial_unknown_m3: 0.00090400000000000007
final_unknown_m3: 0
