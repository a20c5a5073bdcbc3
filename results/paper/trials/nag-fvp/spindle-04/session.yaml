planner: nag-fvp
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
views: 45
candidates: 5755
attempts: 45
budget_used_s: 119.91674852839851
wall_s: 89.969719096000006
stop_reason: budget
initial_unknown_m3: 0.00090420300000000012
final_unknown_m3: 8.3700000000000012e-06
