fruitlets:
  - id: 0
    center:
      x: -0.025048000000000001
      y: -0.113665
      z: 1.154247
    diameter_mm: 10.522
    color: purple
  - id: 1
    center:
      x: -0.035643000000000001
      y: -0.103965
      z: 1.170744
    diameter_mm: 9.2279999999999998
    color: yellow
  - id: 2
    center:
      x: -0.037504999999999997
      y: -0.090470999999999996
      z: 1.153322
    diameter_mm: 12.628
    color: red
  - id: 3
    center:
      x: -0.0064130000000000003
      y: -0.10784100000000001
      z: 1.1402220000000001
    diameter_mm: 10.198
    color: teal
  - id: 4
    center:
      x: -0.012055
      y: -0.11777600000000001
      z: 1.1553020000000001
    diameter_mm: 10.192
    color: blue
  - id: 5
    center:
      x: -0.024150999999999999
      y: -0.120125
      z: 1.1709719999999999
    diameter_mm: 11.682
    color: orange
tag:
  translation:
    x: -0.077799999999999994
    y: -0.132719
    z: 1.1686719999999999
  quaternion:
    w: 0.71750296208947495
    x: 0.69391469808653361
    y: -0.042125958005253261
    z: -0.043557948005431835
  family: tag36h11
  id: 17
  size_m: 0.027949999999999999
