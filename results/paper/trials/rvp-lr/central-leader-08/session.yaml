planner: rvp-lr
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
views: 46
candidates: 5881
attempts: 46
budget_used_s: 118.16294591203997
wall_s: 85.260617859000007
stop_reason: budget
initial_unknown_m3: 0.00091500000000000012
final_unknown_m3: 0
