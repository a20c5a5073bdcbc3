planner: fvp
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
views: 63
candidates: 8046
attempts: 62
budget_used_s: 120.27249622711791
wall_s: 107.67764877800001
stop_reason: budget
initial_unknown_m3: 0.00075945599999999993
final_unknown_m3: 0.00023376600000000002
