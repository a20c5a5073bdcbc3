planner: eds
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
views: 47
candidates: 1175
attempts: 47
budget_used_s: 116.68539925081087
wall_s: 59.835236778999999
stop_reason: budget
initial_unknown_m3: 0.00090533700000000009
final_unknown_m3: 2.3544000000000004e-05
