planner: sm-fvp-hr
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
views: 27
candidates: 3707
attempts: 26
budget_used_s: 121.81518048463671
wall_s: 146.06225993800001
stop_reason: budget
initial_unknown_m3: 0.00090417600000000002
final_unknown_m3: 9.0936000000000012e-05
