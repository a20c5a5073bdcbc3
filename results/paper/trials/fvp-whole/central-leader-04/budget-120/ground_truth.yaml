fruitlets:
  - id: 0
    center:
      x: 0.211669
      y: -0.233182
      z: 0.91323399999999999
    diameter_mm: 11.92
    color: orange
  - id: 1
    center:
      x: 0.19933400000000001
      y: -0.242036
      z: 0.91605700000000001
    diameter_mm: 12.092000000000001
    color: blue
  - id: 2
    center:
      x: 0.203768
      y: -0.229516
      z: 0.89712499999999995
    diameter_mm: 11.696
    color: yellow
  - id: 3
    center:
      x: 0.210622
      y: -0.21808
      z: 0.905694
    diameter_mm: 12.932
    color: red
  - id: 4
    center:
      x: 0.218752
      y: -0.22614000000000001
      z: 0.92369900000000005
    diameter_mm: 12.074
    color: purple
  - id: 5
    center:
      x: 0.20973800000000001
      y: -0.23999300000000001
      z: 0.92740199999999995
    diameter_mm: 8.9000000000000004
    color: teal
tag:
  translation:
    x: 0.249808
    y: -0.24940799999999999
    z: 0.92775399999999997
  quaternion:
    w: 0.70647947487472196
    x: 0.70651451887471539
    y: 0.029360446994793579
    z: 0.029358990994793843
  family: tag36h11
  id: 15
  size_m: 0.027949999999999999
