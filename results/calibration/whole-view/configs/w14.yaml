# A tuning variant of data/configs/fvp-whole.yaml (results/README.md#whole-view-tuning).
name: w14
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
  unknown_depth: 0.10           # unknown space occludes only 0.10 m in front of a fruitlet
  missed_view_spread_deg: 8    # a view that showed less than the map predicted is trusted less within about 8 deg
  min_views: 3                # frames sizing's association needs
  view_gain: 0.5
  surface_samples: 24
  exclusion_margin: 0.004
