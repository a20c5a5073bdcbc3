planner: fvp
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
views: 57
candidates: 8025
attempts: 57
budget_used_s: 119.29498213427316
wall_s: 110.52253919
stop_reason: budget
initial_unknown_m3: 0.00090436500000000007
final_unknown_m3: 2.2707000000000001e-05
