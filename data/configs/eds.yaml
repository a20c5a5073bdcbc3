# Planner variant eds (paper Table I): naive evenly distributed sampler.
# Six viewpoints evenly spaced (Fibonacci spiral) on a partial sphere around the
# Attention Region, as in the paper, visited in the shortest open tour from the
# initial view; unreachable ones are skipped, and the session ends when the
# sphere is used up. The dual map is still integrated and charged.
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
  sphere_points: 6          # the paper: "6 viewpoints sampled from a partial Fibonacci sphere"
motion:
  max_attempts: 6
