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
views: 39
candidates: 4979
attempts: 40
budget_used_s: 116.94408090705666
wall_s: 83.419414592999999
stop_reason: budget
initial_unknown_m3: 0.00090441899999999995
final_unknown_m3: 9.8550000000000014e-06
