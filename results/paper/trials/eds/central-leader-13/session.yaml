planner: eds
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
views: 45
candidates: 1152
attempts: 47
budget_used_s: 118.22263773233163
wall_s: 58.547556739999997
stop_reason: budget
initial_unknown_m3: 0.00090482399999999993
final_unknown_m3: 1.9359000000000006e-05
