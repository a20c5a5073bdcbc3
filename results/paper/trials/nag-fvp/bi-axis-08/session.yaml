planner: nag-fvp
seed: 5345325737447236541
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.33453666666666665
    y: -1.1756186666666666
    z: 0.81469933333333344
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 41
candidates: 5239
attempts: 42
budget_used_s: 118.77435038530351
wall_s: 159.851979465
stop_reason: budget
initial_unknown_m3: 0.00090471600000000007
final_unknown_m3: 7.5059999999999998e-06
