planner: rvp-hr
seed: 1852416304627502498
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.63596200000000003
    y: -1.2459886666666666
    z: 0.96842333333333352
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 23
candidates: 2940
attempts: 23
budget_used_s: 121.32246335721238
wall_s: 126.722809735
stop_reason: budget
initial_unknown_m3: 0.00090585000000000004
final_unknown_m3: 3.2534999999999999e-05
