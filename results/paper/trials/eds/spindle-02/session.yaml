planner: eds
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
views: 46
candidates: 1131
attempts: 48
budget_used_s: 119.36853236668242
wall_s: 79.299381206000007
stop_reason: exhausted
initial_unknown_m3: 0.00090417600000000002
final_unknown_m3: 5.5079999999999996e-06
