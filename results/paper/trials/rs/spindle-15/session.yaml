planner: rs
seed: 4236481741158491915
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.37781766666666661
    y: -1.2168563333333333
    z: 0.75803833333333337
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 51
candidates: 811
attempts: 52
budget_used_s: 119.83117012454983
wall_s: 51.802845498000003
stop_reason: budget
initial_unknown_m3: 0.00075945599999999993
final_unknown_m3: 0.00013076100000000002
