planner: nag-fvp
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
views: 43
candidates: 5499
attempts: 43
budget_used_s: 118.4215011436748
wall_s: 87.679815774999994
stop_reason: budget
initial_unknown_m3: 0.00090482399999999993
final_unknown_m3: 1.5012e-05
