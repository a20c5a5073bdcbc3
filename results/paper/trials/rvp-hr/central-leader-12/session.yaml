planner: rvp-hr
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
views: 23
candidates: 2942
attempts: 26
budget_used_s: 118.61351982834836
wall_s: 115.01028830200001
stop_reason: budget
initial_unknown_m3: 0.00090504000000000008
final_unknown_m3: 6.9930000000000006e-06
