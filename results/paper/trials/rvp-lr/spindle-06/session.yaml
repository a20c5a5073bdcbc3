planner: rvp-lr
seed: 3130681422306503102
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.13549333333333333
    y: -1.1824661666666667
    z: 0.993062
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 47
candidates: 6009
attempts: 49
budget_used_s: 119.55225365244722
wall_s: 71.400391149000001
stop_reason: budget
initial_unknown_m3: 0.00071400000000000012
final_unknown_m3: 0
