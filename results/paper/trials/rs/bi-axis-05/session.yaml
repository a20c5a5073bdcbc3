planner: rs
seed: 4940547877838082896
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.55974700000000011
    y: -1.1230553333333333
    z: 0.99273133333333352
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 49
candidates: 781
attempts: 49
budget_used_s: 118.81587585917728
wall_s: 51.166401473999997
stop_reason: budget
initial_unknown_m3: 0.00090525600000000012
final_unknown_m3: 1.3689000000000001e-05
