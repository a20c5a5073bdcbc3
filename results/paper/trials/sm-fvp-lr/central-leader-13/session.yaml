planner: sm-fvp-lr
seed: 7627860836094169644
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.67869016666666671
    y: -1.279385
    z: 0.97890400000000011
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 55
candidates: 3763
attempts: 55
budget_used_s: 119.69361842764384
wall_s: 90.482492176999997
stop_reason: budget
initial_unknown_m3: 0.00088900000000000003
final_unknown_m3: 0
