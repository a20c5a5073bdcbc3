planner: rvp-hr
seed: 463850742300007028
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.20898049999999999
    y: -1.1814911666666665
    z: 0.65386849999999996
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 22
candidates: 2813
attempts: 25
budget_used_s: 123.33224891822924
wall_s: 129.43498133200001
stop_reason: budget
initial_unknown_m3: 0.0009042840000000001
final_unknown_m3: 3.1751999999999997e-05
