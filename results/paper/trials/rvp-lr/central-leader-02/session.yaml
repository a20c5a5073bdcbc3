planner: rvp-lr
seed: 6504670027370821105
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.4726245
    y: -1.16025325
    z: 0.66384100000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 43
candidates: 5499
attempts: 50
budget_used_s: 118.21855897679453
wall_s: 91.796107004999996
stop_reason: budget
initial_unknown_m3: 0.000892
final_unknown_m3: 2.0000000000000003e-06
