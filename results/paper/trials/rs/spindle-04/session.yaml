planner: rs
seed: 7870404698847768822
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.073413666666666669
    y: -1.2068300000000001
    z: 1.2140066666666667
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 51
candidates: 816
attempts: 53
budget_used_s: 119.50283314213861
wall_s: 61.237636289000001
stop_reason: budget
initial_unknown_m3: 0.00090420300000000012
final_unknown_m3: 2.3814000000000003e-05
