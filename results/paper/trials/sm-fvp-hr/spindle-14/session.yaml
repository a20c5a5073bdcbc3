planner: sm-fvp-hr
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
views: 32
candidates: 4090
attempts: 31
budget_used_s: 121.59003767965154
wall_s: 123.275860474
stop_reason: budget
initial_unknown_m3: 0.00090593100000000012
final_unknown_m3: 0.00027156599999999999
