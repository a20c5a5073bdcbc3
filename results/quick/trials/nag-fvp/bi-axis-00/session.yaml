planner: nag-fvp
seed: 5572423863629439890
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.29649866666666669
    y: -1.0252686666666666
    z: 0.7018833333333333
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 43
candidates: 5497
attempts: 48
budget_used_s: 118.51295864190487
wall_s: 77.968432113000006
stop_reason: budget
initial_unknown_m3: 0.00090423000000000001
final_unknown_m3: 8.7749999999999998e-06
