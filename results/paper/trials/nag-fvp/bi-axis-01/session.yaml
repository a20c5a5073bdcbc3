planner: nag-fvp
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
views: 44
candidates: 5622
attempts: 43
budget_used_s: 120.00242424149343
wall_s: 74.321869046000003
stop_reason: budget
initial_unknown_m3: 0.00090544500000000006
final_unknown_m3: 4.4549999999999997e-06
