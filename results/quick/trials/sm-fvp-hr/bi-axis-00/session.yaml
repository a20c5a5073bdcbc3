planner: sm-fvp-hr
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
views: 25
candidates: 3705
attempts: 25
budget_used_s: 119.44371722846078
wall_s: 119.53423852100001
stop_reason: budget
initial_unknown_m3: 0.00090423000000000001
final_unknown_m3: 0.00014361300000000001
