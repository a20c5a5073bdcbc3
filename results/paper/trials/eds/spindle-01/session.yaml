planner: eds
seed: 7518864802646303119
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.39870299999999997
    y: -1.1670373333333333
    z: 0.85339349999999992
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 47
candidates: 1163
attempts: 48
budget_used_s: 119.97649675680211
wall_s: 60.760657574
stop_reason: exhausted
initial_unknown_m3: 0.00090471600000000007
final_unknown_m3: 5.8050000000000003e-06
