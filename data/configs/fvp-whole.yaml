# fvp-whole: beyond the paper (docs/design.md#whole-view-planner). FVP's dual
# map and Attention-Region discovery; each candidate is scored by the
# whole-view gain it buys per second of robot time,
#   U = [sum_i max(0, v_i(c) - v_i*) + mu * sum_{n_i<3} v_i(c) + lambda * IG(c)] / T(c).
name: fvp-whole
description: "Whole-view planner: FVP's dual map and ROI sampling plus views around every fruitlet not yet seen whole, scored by visible-share gain + attention IG per second of robot time"
sampler: roi_fibonacci
information_gain: whole_view
map:
  mode: dual
  coarse_resolution: 0.01
  fine_resolution: 0.003
  max_range: 0.6
sampling:
  sensor_distance: 0.40
  cap_half_angle_deg: 60
  points_per_target: 8
  max_targets: 16
  fallback_points: 48
gain:
  rays_x: 32
  rays_y: 24
  max_range: 0.6
utility:
  threshold: 0.0              # try a view only when it buys something
motion:
  max_attempts: 16
whole_view:
  lambda: 1.0                 # see docs/design.md#whole-view-planner for the choices
  exploration: unknown        # IG(c) counts unknown voxels in the whole view, not only the attended ones
  whole_threshold: 0.9        # sizing's whole-view fill gate is 0.9
  unknown_free_path: 0.03     # canopy not yet seen: exp(-s / 0.03 m) through a voxel of edge s
  unknown_depth: 0.10         # ... but only 10 cm in front of a fruitlet: beyond is open air (chosen on seed 9401)
  missed_view_spread_deg: 15  # a view that showed less than the map predicted makes those within ~15 deg promise less (seeds 9201, 9301, 9401)
  min_views: 3                # frames sizing's association needs
  view_gain: 0.5
  surface_samples: 24
  exclusion_margin: 0.004
