planner: rvp-hr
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
views: 24
candidates: 3070
attempts: 24
budget_used_s: 122.38790628274066
wall_s: 113.809518481
stop_reason: budget
initial_unknown_m3: 0.00090547200000000016
final_unknown_m3: 1.2420000000000001e-05
