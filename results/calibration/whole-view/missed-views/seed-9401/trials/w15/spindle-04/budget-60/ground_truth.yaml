fruitlets:
  - id: 0
    center:
      x: 0.118826
      y: -0.33482299999999998
      z: 1.4987900000000001
    diameter_mm: 11.145999999999999
    color: purple
  - id: 1
    center:
      x: 0.130415
      y: -0.33871400000000002
      z: 1.5072509999999999
    diameter_mm: 8.1340000000000003
    color: blue
  - id: 2
    center:
      x: 0.123085
      y: -0.31962200000000002
      z: 1.49329
    diameter_mm: 7.0579999999999998
    color: red
  - id: 3
    center:
      x: 0.105765
      y: -0.32513900000000001
      z: 1.492543
    diameter_mm: 9.516
    color: yellow
  - id: 4
    center:
      x: 0.114527
      y: -0.35133300000000001
      z: 1.5005520000000001
    diameter_mm: 7.242
    color: teal
tag:
  translation:
    x: 0.070935999999999999
    y: -0.35748600000000003
    z: 1.471182
  quaternion:
    w: 0.71063361618394172
    x: 0.69911360418095969
    y: -0.05539880701433951
    z: -0.0563116700145758
  family: tag36h11
  id: 7
  size_m: 0.027949999999999999
