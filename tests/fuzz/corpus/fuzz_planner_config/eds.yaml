# Planner variant eds (paper Table I): naive evenly distributed sampler.
# Viewpoints evenly spaced (Fibonacci spiral) on a partial sphere around the
# Attention Region, visited in spiral order from the pole (the view straight
# from the robot side) outward; unreachable ones are skipped, and the session
# ends when the sphere is used up. The dual map is still integrated and charged.
name: eds
description: "Evenly spaced viewpoints on a partial sphere around the Attention Region"
sampler: even_sphere
information_gain: none
map:
  mode: dual
  coarse_resolution: 0.01
  fine_resolution: 0.003
  max_range: 0.6
sampling:
  sphere_distance: 0.40
  cap_half_angle_deg: 60
  sphere_points: 48         # about as many views as the budget pays for (RS takes ~50)
motion:
  max_attempts: 48
