planner: eds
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
views: 47
candidates: 1155
attempts: 48
budget_used_s: 119.88732062528041
wall_s: 56.112052585000001
stop_reason: exhausted
initial_unknown_m3: 0.00090393299999999999
final_unknown_m3: 3.0482999999999999e-05
