fruitlets:
  - id: 0
    center:
      x: -0.29029500000000003
      y: -0.16652
      z: 1.209166
    diameter_mm: 9.5099999999999998
    color: blue
  - id: 1
    center:
      x: -0.30319499999999999
      y: -0.169206
      z: 1.2137640000000001
    diameter_mm: 12.994
    color: teal
  - id: 2
    center:
      x: -0.30107
      y: -0.17161799999999999
      z: 1.192275
    diameter_mm: 11.74
    color: orange
  - id: 3
    center:
      x: -0.29971100000000001
      y: -0.15077699999999999
      z: 1.1927719999999999
    diameter_mm: 7.2940000000000005
    color: red
  - id: 4
    center:
      x: -0.28346900000000003
      y: -0.148676
      z: 1.205241
    diameter_mm: 13.129999999999999
    color: yellow
  - id: 5
    center:
      x: -0.28253099999999998
      y: -0.15719
      z: 1.218572
    diameter_mm: 11.366
    color: purple
tag:
  translation:
    x: -0.33894099999999999
    y: -0.17885200000000001
    z: 1.2141500000000001
  quaternion:
    w: 0.69402703154220524
    x: 0.71978357752521571
    y: 0.011107491992673265
    z: 0.010710024992935444
  family: tag36h11
  id: 20
  size_m: 0.027949999999999999
