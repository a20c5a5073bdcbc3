planner: sm-fvp-hr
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
views: 33
candidates: 4218
attempts: 32
budget_used_s: 121.6064551318776
wall_s: 118.443164345
stop_reason: budget
initial_unknown_m3: 0.00075945599999999993
final_unknown_m3: 0.00033839100000000001
