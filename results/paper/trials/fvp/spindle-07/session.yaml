planner: fvp
seed: 1401930679515757701
budget_s: 120
compute_time: measured
capture_latency_s: 1
cloud_stride: 6
disparity_margin: 0.01
image_width: 1440
image_height: 1080
robot_base:
  translation:
    x: -0.0032178000000000007
    y: -1.2040016
    z: 0.80951180000000011
  quaternion:
    w: 1
    x: -0
    y: 0
    z: -0
views: 47
candidates: 6868
attempts: 49
budget_used_s: 117.87169444150402
wall_s: 79.795144402000005
stop_reason: budget
initial_unknown_m3: 0.00090495899999999999
final_unknown_m3: 6.2370000000000006e-06
