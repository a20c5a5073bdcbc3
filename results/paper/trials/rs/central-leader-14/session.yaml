planner: rs
seed: 6977936350237616837
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.29341499999999998
    y: -1.6168994999999999
    z: 0.72684074999999992
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 50
candidates: 800
attempts: 50
budget_used_s: 119.74474490333895
wall_s: 60.088576052000001
stop_reason: budget
initial_unknown_m3: 0.00090409500000000005
final_unknown_m3: 5.8860000000000009e-05
