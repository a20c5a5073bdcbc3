planner: rvp-hr
seed: 1020319545239530389
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.11023366666666667
    y: -1.3618239999999999
    z: 0.631606
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 22
candidates: 2810
attempts: 24
budget_used_s: 123.23283207844402
wall_s: 154.30689178
stop_reason: budget
initial_unknown_m3: 0.00090417600000000002
final_unknown_m3: 5.3189999999999997e-05
