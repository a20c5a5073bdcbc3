planner: sm-fvp-lr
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
views: 54
candidates: 7730
attempts: 55
budget_used_s: 120.04934089162781
wall_s: 101.47046167400001
stop_reason: budget
initial_unknown_m3: 0.00075600000000000005
final_unknown_m3: 4.0000000000000007e-06
