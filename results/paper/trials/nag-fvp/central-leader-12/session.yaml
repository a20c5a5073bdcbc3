planner: nag-fvp
seed: 7557269062189444755
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.31280279999999999
    y: -1.1889466
    z: 1.0811098000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 41
candidates: 5218
attempts: 41
budget_used_s: 119.44050254164287
wall_s: 87.937827927000001
stop_reason: budget
initial_unknown_m3: 0.00090431100000000009
final_unknown_m3: 2.5866000000000003e-05
