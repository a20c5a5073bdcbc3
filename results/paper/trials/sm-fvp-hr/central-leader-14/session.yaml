planner: sm-fvp-hr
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
views: 38
candidates: 4859
attempts: 37
budget_used_s: 120.07966266380136
wall_s: 113.882205443
stop_reason: budget
initial_unknown_m3: 0.00090409500000000005
final_unknown_m3: 0.000210492
