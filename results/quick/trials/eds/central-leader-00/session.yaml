planner: eds
seed: 5034808883690961130
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: 0.39353424999999997
    y: -1.1864975
    z: 0.82363800000000009
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 45
candidates: 1170
attempts: 45
budget_used_s: 118.59260265557816
wall_s: 57.843779957999999
stop_reason: budget
initial_unknown_m3: 0.00090441899999999995
final_unknown_m3: 3.1940999999999998e-05
