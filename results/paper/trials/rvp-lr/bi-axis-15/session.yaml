planner: rvp-lr
seed: 1944457000479005428
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.027576666666666666
    y: -1.1204393333333333
    z: 1.1601800000000002
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 44
candidates: 5621
attempts: 45
budget_used_s: 118.02692114148527
wall_s: 81.373162605000005
stop_reason: budget
initial_unknown_m3: 0.00090700000000000004
final_unknown_m3: 4.8999999999999998e-05
