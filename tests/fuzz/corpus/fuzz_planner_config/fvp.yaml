# Planner variant fvp (paper Table I; docs/design.md#planner-variants).
name: fvp
description: "Fruitlet Viewpoint Planner: dual map (1 cm coarse + 3 mm fine ROI octree), ROI-targeted Fibonacci sampling, attention IG"
sampler: roi_fibonacci
information_gain: attention
map:
  mode: dual
  coarse_resolution: 0.01
  fine_resolution: 0.003
  max_range: 0.6
sampling:
  sensor_distance: 0.40      # >= 0.33 m: SGBM with 320 disparities (docs/design.md#camera)
  cap_half_angle_deg: 60     # partial sphere around the robot side
  points_per_target: 8
  max_targets: 16
  fallback_points: 48        # around the Attention Region while no ROI frontier exists
gain:
  rays_x: 32
  rays_y: 24
  max_range: 0.6
utility:
  alpha: 0.2                 # per metre of camera travel
  threshold: 0.0              # try a view only when its IG outweighs its travel cost
motion:
  max_attempts: 16
