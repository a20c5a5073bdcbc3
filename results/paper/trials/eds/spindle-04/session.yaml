planner: eds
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
views: 44
candidates: 1130
attempts: 47
budget_used_s: 117.36749468477026
wall_s: 62.400922455
stop_reason: budget
initial_unknown_m3: 0.00090420300000000012
final_unknown_m3: 1.9332000000000004e-05
