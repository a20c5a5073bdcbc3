planner: rs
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
views: 50
candidates: 800
attempts: 53
budget_used_s: 118.39957948239173
wall_s: 71.448897177999996
stop_reason: budget
initial_unknown_m3: 0.00090498599999999998
final_unknown_m3: 5.2379999999999997e-06
