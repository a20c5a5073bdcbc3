planner: fvp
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
views: 63
candidates: 8054
attempts: 63
budget_used_s: 119.94315710447674
wall_s: 99.315288430999999
stop_reason: budget
initial_unknown_m3: 0.00090544500000000006
final_unknown_m3: 0.00014129100000000001
