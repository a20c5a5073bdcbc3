planner: sm-fvp-hr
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
views: 28
candidates: 3579
attempts: 27
budget_used_s: 123.67542714598402
wall_s: 126.387315495
stop_reason: budget
initial_unknown_m3: 0.00090512100000000005
final_unknown_m3: 0.00012792599999999999
