fruitlets:
  - id: 0
    center:
      x: 0.1024
      y: -0.225549
      z: 1.162115
    diameter_mm: 7.5180000000000007
    color: blue
  - id: 1
    center:
      x: 0.105742
      y: -0.22439400000000001
      z: 1.1419159999999999
    diameter_mm: 12.264000000000001
    color: teal
  - id: 2
    center:
      x: 0.102252
      y: -0.24893299999999999
      z: 1.169197
    diameter_mm: 10.81
    color: orange
  - id: 3
    center:
      x: 0.090624999999999997
      y: -0.21996199999999999
      z: 1.16445
    diameter_mm: 10.619999999999999
    color: yellow
tag:
  translation:
    x: 0.046420999999999997
    y: -0.255606
    z: 1.174059
  quaternion:
    w: 0.73507101335272085
    x: 0.6724425223226691
    y: 0.058422092028033619
    z: 0.06386328103064455
  family: tag36h11
  id: 11
  size_m: 0.027949999999999999
