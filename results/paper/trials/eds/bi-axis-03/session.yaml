planner: eds
seed: 1862045248003229222
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.36312183333333331
    y: -1.00979
    z: 0.78977750000000002
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 46
candidates: 1140
attempts: 48
budget_used_s: 118.68418516317622
wall_s: 68.615804186999995
stop_reason: exhausted
initial_unknown_m3: 0.00090541800000000006
final_unknown_m3: 7.4790000000000007e-05
