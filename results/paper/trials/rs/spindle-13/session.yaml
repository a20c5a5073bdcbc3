planner: rs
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
views: 50
candidates: 798
attempts: 51
budget_used_s: 117.87002497010597
wall_s: 61.243378219999997
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 2.1303000000000003e-05
