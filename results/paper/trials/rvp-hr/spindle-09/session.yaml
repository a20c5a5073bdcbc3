planner: rvp-hr
seed: 3264610140927835963
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.34597566666666668
    y: -1.2207429999999999
    z: 0.72746066666666664
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 26
candidates: 3319
attempts: 25
budget_used_s: 124.14844986860037
wall_s: 115.646046732
stop_reason: budget
initial_unknown_m3: 0.00084412800000000009
final_unknown_m3: 0.000167913
