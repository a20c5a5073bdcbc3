planner: rvp-hr
seed: 1436737650231387206
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.31984500000000005
    y: -1.4989195999999998
    z: 1.2307733999999997
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 22
candidates: 2812
attempts: 21
budget_used_s: 123.58758005262914
wall_s: 127.86932306
stop_reason: budget
initial_unknown_m3: 0.00090509400000000006
final_unknown_m3: 1.3365000000000002e-05
