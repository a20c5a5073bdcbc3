planner: sm-fvp-lr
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
views: 49
candidates: 4735
attempts: 51
budget_used_s: 117.41275828138819
wall_s: 78.988464394999994
stop_reason: budget
initial_unknown_m3: 0.00091100000000000003
final_unknown_m3: 0
