planner: fvp
seed: 1852416304627502498
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.63596200000000003
    y: -1.2459886666666666
    z: 0.96842333333333352
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 58
candidates: 7763
attempts: 58
budget_used_s: 118.37759923759448
wall_s: 105.545921068
stop_reason: budget
initial_unknown_m3: 0.00090582300000000004
final_unknown_m3: 2.3544000000000004e-05
