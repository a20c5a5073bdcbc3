planner: nag-fvp
seed: 7204248358266395303
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.49363916666666663
    y: -1.351423
    z: 0.73511866666666681
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 37
candidates: 4726
attempts: 46
budget_used_s: 119.87008949289837
wall_s: 108.061669587
stop_reason: budget
initial_unknown_m3: 0.00090439200000000006
final_unknown_m3: 1.6389000000000002e-05
