planner: sm-fvp-hr
seed: 1862045248003229222
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.36312183333333331
    y: -1.00979
    z: 0.78977750000000002
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 32
candidates: 4089
attempts: 31
budget_used_s: 121.78521610177137
wall_s: 128.44128921399999
stop_reason: budget
initial_unknown_m3: 0.00090541800000000006
final_unknown_m3: 0.00016578
