planner: nag-fvp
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
views: 44
candidates: 5624
attempts: 44
budget_used_s: 119.57921110122059
wall_s: 92.682875924000001
stop_reason: budget
initial_unknown_m3: 0.00090436500000000007
final_unknown_m3: 4.8060000000000002e-06
