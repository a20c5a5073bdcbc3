planner: sm-fvp-hr
seed: 7557269062189444755
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.31280279999999999
    y: -1.1889466
    z: 1.0811098000000001
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 25
candidates: 3776
attempts: 24
budget_used_s: 122.88793231525628
wall_s: 128.78065589900001
stop_reason: budget
initial_unknown_m3: 0.00090431100000000009
final_unknown_m3: 5.2623000000000001e-05
