planner: rs
seed: 8098545576967083150
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.163243
    y: -1.1343466666666666
    z: 0.66238966666666665
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 50
candidates: 800
attempts: 50
budget_used_s: 116.80449416651608
wall_s: 61.019925561999997
stop_reason: budget
initial_unknown_m3: 0.00090533700000000009
final_unknown_m3: 1.8845999999999999e-05
