planner: rvp-hr
seed: 1083002582326855603
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.16911180000000001
    y: -1.2112059999999998
    z: 0.85824979999999984
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 24
candidates: 3070
attempts: 23
budget_used_s: 123.05884780455632
wall_s: 115.156067441
stop_reason: budget
initial_unknown_m3: 0.00090587700000000014
final_unknown_m3: 2.6864999999999998e-05
