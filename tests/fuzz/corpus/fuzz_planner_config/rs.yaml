# Planner variant rs (paper Table I): naive random sampler. Viewpoints drawn
# uniformly on a partial sphere around the Attention Region, looking at its
# centre, tried in the order drawn. The dual map is still integrated (and its
# cost charged) so that the session records the same map as FVP would.
name: rs
description: "Random viewpoints on a partial sphere around the Attention Region"
sampler: random_sphere
information_gain: none
map:
  mode: dual
  coarse_resolution: 0.01
  fine_resolution: 0.003
  max_range: 0.6
sampling:
  sphere_distance: 0.40
  cap_half_angle_deg: 60
  random_candidates: 16
motion:
  max_attempts: 16
