planner: nag-fvp
seed: 444008549928585443
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.024430166666666666
    y: -1.0585564999999999
    z: 1.0758663333333336
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 43
candidates: 5500
attempts: 46
budget_used_s: 118.48213417861982
wall_s: 76.109441713999999
stop_reason: budget
initial_unknown_m3: 0.00090512100000000005
final_unknown_m3: 7.0469999999999996e-06
