fruitlets:
  - id: 0
    center:
      x: 0.22817200000000001
      y: -0.13234499999999999
      z: 1.707705
    diameter_mm: 13.636000000000001
    color: blue
  - id: 1
    center:
      x: 0.220444
      y: -0.14206199999999999
      z: 1.7159359999999999
    diameter_mm: 9.984
    color: yellow
  - id: 2
    center:
      x: 0.23588799999999999
      y: -0.145457
      z: 1.700666
    diameter_mm: 13.07
    color: orange
  - id: 3
    center:
      x: 0.23168800000000001
      y: -0.12281599999999999
      z: 1.69333
    diameter_mm: 12.984
    color: teal
  - id: 4
    center:
      x: 0.21071300000000001
      y: -0.12634699999999999
      z: 1.7101679999999999
    diameter_mm: 13.096
    color: purple
tag:
  translation:
    x: 0.166962
    y: -0.153085
    z: 1.7127250000000001
  quaternion:
    w: 0.72777068432691017
    x: 0.68342155330698906
    y: 0.039233618017623512
    z: 0.041779597018767156
  family: tag36h11
  id: 1
  size_m: 0.027949999999999999
