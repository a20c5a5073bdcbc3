planner: rvp-hr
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
views: 21
candidates: 2685
attempts: 23
budget_used_s: 117.49589640812512
wall_s: 128.46488116899999
stop_reason: budget
initial_unknown_m3: 0.00090482399999999993
final_unknown_m3: 2.5920000000000003e-05
