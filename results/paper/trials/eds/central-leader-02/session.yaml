planner: eds
seed: 6504670027370821105
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.4726245
    y: -1.16025325
    z: 0.66384100000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 45
candidates: 1131
attempts: 48
budget_used_s: 118.76952675267967
wall_s: 64.633241025999993
stop_reason: budget
initial_unknown_m3: 0.00090493200000000011
final_unknown_m3: 2.2140000000000001e-05
