planner: fvp
seed: 3614861328350280220
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.52277800000000008
    y: -1.0603543333333332
    z: 1.1190796666666667
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 62
candidates: 7923
attempts: 62
budget_used_s: 119.52799035443945
wall_s: 111.261913068
stop_reason: budget
initial_unknown_m3: 0.00090504000000000008
final_unknown_m3: 0.00010970100000000001
