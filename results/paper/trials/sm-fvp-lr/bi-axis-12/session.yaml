planner: sm-fvp-lr
seed: 7561566014110709540
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.26132666666666665
    y: -1.176809
    z: 1.1261246666666667
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 48
candidates: 3674
attempts: 50
budget_used_s: 118.50078172098196
wall_s: 74.272561925000005
stop_reason: budget
initial_unknown_m3: 0.00089900000000000006
final_unknown_m3: 0
