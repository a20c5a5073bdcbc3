planner: nag-fvp
seed: 5933477767306812568
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.65226633333333328
    y: -1.0024284999999999
    z: 1.1248485000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 43
candidates: 5496
attempts: 43
budget_used_s: 119.95506412742981
wall_s: 82.380206391000002
stop_reason: budget
initial_unknown_m3: 0.00090393299999999999
final_unknown_m3: 2.0034000000000002e-05
