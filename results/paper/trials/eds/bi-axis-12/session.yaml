planner: eds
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
candidates: 1176
attempts: 48
budget_used_s: 118.73936003530471
wall_s: 58.302719869999997
stop_reason: budget
initial_unknown_m3: 0.00090455400000000001
final_unknown_m3: 1.2420000000000001e-05
