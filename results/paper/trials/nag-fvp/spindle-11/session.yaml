planner: nag-fvp
seed: 3942294081405431600
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.040123000000000006
    y: -1.0919563999999999
    z: 0.63720460000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 42
candidates: 5367
attempts: 41
budget_used_s: 120.45505105674692
wall_s: 94.296582942000001
stop_reason: budget
initial_unknown_m3: 0.00090593100000000012
final_unknown_m3: 1.4499000000000001e-05
