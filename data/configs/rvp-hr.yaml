# Planner variant rvp-hr (paper Table I): Zaenker et al.'s ROI viewpoint planner
# ("Viewpoint planning for fruit size and position estimation", 2020) on one
# octree: ROI-frontier targets, each candidate a random target seen from a
# random direction at a random distance in [0.3, 0.5] m, unobserved-voxel IG,
# utility IG - 0.2/m * distance.
name: rvp-hr
description: "ROI viewpoint planner (Zaenker et al.) on one 3 mm octree"
sampler: roi_random
information_gain: unknown
map:
  mode: single_fine
  coarse_resolution: 0.01
  fine_resolution: 0.003
  max_range: 0.6
sampling:
  min_distance: 0.30
  max_distance: 0.50
  cap_half_angle_deg: 60
  random_candidates: 128     # as many candidates per round as FVP's 16 targets x 8 points
  sensor_distance: 0.40      # fallback cap around the Attention Region
  fallback_points: 48
gain:
  rays_x: 32
  rays_y: 24
  max_range: 0.6
utility:
  alpha: 0.2
  threshold: 0.0              # try a view only when its IG outweighs its travel cost
motion:
  max_attempts: 16
