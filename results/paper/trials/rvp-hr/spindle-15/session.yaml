planner: rvp-hr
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
views: 26
candidates: 3323
attempts: 25
budget_used_s: 124.17773756826774
wall_s: 111.10247282900001
stop_reason: budget
initial_unknown_m3: 0.00075929399999999998
final_unknown_m3: 0.000153738
