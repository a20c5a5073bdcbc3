planner: sm-fvp-hr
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
views: 29
candidates: 3964
attempts: 29
budget_used_s: 119.61070165093436
wall_s: 127.845135887
stop_reason: budget
initial_unknown_m3: 0.00090455400000000001
final_unknown_m3: 0.00013400100000000002
