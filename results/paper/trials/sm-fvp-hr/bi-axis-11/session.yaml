planner: sm-fvp-hr
seed: 7734211574279168634
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.13238880000000003
    y: -1.0753956
    z: 0.69800359999999995
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 31
candidates: 4348
attempts: 30
budget_used_s: 120.21719627174228
wall_s: 156.70908943500001
stop_reason: budget
initial_unknown_m3: 0.00090463499999999999
final_unknown_m3: 0.00016532100000000001
