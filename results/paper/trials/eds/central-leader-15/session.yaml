planner: eds
seed: 8321478774851959502
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.48292216666666671
    y: -1.2326526666666666
    z: 1.1492151666666666
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 45
candidates: 1149
attempts: 46
budget_used_s: 118.49644155943434
wall_s: 49.807311337000002
stop_reason: budget
initial_unknown_m3: 0.00069387300000000012
final_unknown_m3: 4.9410000000000006e-06
