planner: fvp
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
views: 52
candidates: 7254
attempts: 52
budget_used_s: 118.71052491935397
wall_s: 89.999241574999999
stop_reason: budget
initial_unknown_m3: 0.00090423000000000001
final_unknown_m3: 5.6079000000000003e-05
