planner: sm-fvp-hr
seed: 220516413303295762
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.16048899999999999
    y: -0.97056049999999994
    z: 0.7666710000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 36
candidates: 4594
attempts: 36
budget_used_s: 118.46899168035954
wall_s: 113.10848715100001
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 0.00019874700000000001
