planner: eds
seed: 8687608297753778392
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.38900060000000003
    y: -1.118617
    z: 0.95155679999999998
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 45
candidates: 1139
attempts: 47
budget_used_s: 117.68857325814275
wall_s: 50.766272497999999
stop_reason: budget
initial_unknown_m3: 0.00090544500000000006
final_unknown_m3: 8.3970000000000011e-06
