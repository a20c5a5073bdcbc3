fruitlets:
  - {id: 0, center: {x: 0.01, y: 0.02, z: 1.1}, diameter_mm: 12.5, color: purple}
  - {id: 1, center: {x: -0.02, y: 0.0, z: 1.12}, diameter_mm: 10.25, color: green}
tag:
  family: tag36h11
  id: 3
  size_m: 0.02795
  translation: {x: 0, y: 0.05, z: 1.0}
  quaternion: {w: 1, x: 0, y: 0, z: 0}
