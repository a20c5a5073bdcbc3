planner: sm-fvp-hr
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
views: 33
candidates: 4218
attempts: 32
budget_used_s: 120.44607591228078
wall_s: 180.542603781
stop_reason: budget
initial_unknown_m3: 0.00090439200000000006
final_unknown_m3: 0.00032324400000000004
