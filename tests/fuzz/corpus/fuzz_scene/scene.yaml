# fvp synthetic orchard scene. World: metres, z up, trunk at the origin, row along x,
# robot side y < 0 (cameras look along +y at the target cluster).
format: fvp-sim-scene/1
topology: spindle
foliage: medium
seed: 1
target_cluster: 0
tag: {family: tag36h11, id: 11, size_m: 0.02795, translation: {x: -0.16086, y: -0.147788, z: 1.422698}, quaternion: {w: 0.683839512, x: 0.723334386, y: 0.069513151, z: 0.065717654}}
clusters:
  - {id: 0, spur: {x: -0.212779, y: -0.118284, z: 1.428084}, fruitlets: [0, 1, 2, 3, 4]}
  - {id: 1, spur: {x: -0.161684, y: -0.068451, z: 1.458181}, fruitlets: [5, 6, 7]}
  - {id: 2, spur: {x: -0.114133, y: -0.011545, z: 1.45281}, fruitlets: [8, 9, 10, 11, 12]}
# fruitlets: ellipsoid semi-axes radii (m) along the quaternion's x, y, z axes;
# diameter_mm = caliper (minor) diameter, informational.
fruitlets:
  - {id: 0, cluster: 0, color: purple, diameter_mm: 7.668, center: {x: -0.215096, y: -0.120772, z: 1.409407}, quaternion: {w: 0.224035, x: 0.947591, y: -0.216972, z: -0.069297}, radii: [0.003834, 0.003979, 0.004316]}
  - {id: 1, cluster: 0, color: yellow, diameter_mm: 7.296, center: {x: -0.229283, y: -0.119028, z: 1.417786}, quaternion: {w: 0.51732, x: 0.15536, y: -0.837364, z: -0.084051}, radii: [0.003648, 0.00377, 0.004321]}
  - {id: 2, cluster: 0, color: blue, diameter_mm: 7.714, center: {x: -0.205776, y: -0.109774, z: 1.414797}, quaternion: {w: 0.277934, x: -0.124898, y: 0.941254, z: 0.145582}, radii: [0.003857, 0.003898, 0.004218]}
# segments: [ax, ay, az, radius_a, bx, by, bz, radius_b, group, pedicel]
# group = wind group (-1 static, k = moves with cluster k)
segments:
  - [0, 0, 0, 0.035, -0.007131, -0.000921, 0.199871, 0.032923, -1, 0]
  - [-0.007131, -0.000921, 0.199871, 0.032923, -0.020299, 0.00312, 0.399396, 0.030846, -1, 0]
  - [-0.020299, 0.00312, 0.399396, 0.030846, -0.028777, 0.012778, 0.598982, 0.028769, -1, 0]
# leaves: [base xyz, direction xyz, normal xyz, length, width, curl, shade, group]
leaves:
  - [-0.213708, -0.115831, 1.426629, -0.309732, 0.817848, -0.484966, -0.213313, 0.437277, 0.873662, 0.076197, 0.033195, 0.147223, 0.85314, 0]
  - [-0.210722, -0.117318, 1.426126, 0.685855, 0.321997, -0.652626, 0.502133, 0.439722, 0.744652, 0.075651, 0.038511, 0.164905, 1.17215, 0]
  - [-0.158771, -0.068447, 1.457461, 0.970821, 0.001426, -0.239802, 0.23532, -0.198189, 0.951497, 0.086344, 0.044928, 0.094558, 0.988553, 1]
