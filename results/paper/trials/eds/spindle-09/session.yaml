planner: eds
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
views: 45
candidates: 1152
attempts: 47
budget_used_s: 118.38236876501526
wall_s: 57.870063360000003
stop_reason: budget
initial_unknown_m3: 0.00084483000000000008
final_unknown_m3: 0.00013254300000000002
