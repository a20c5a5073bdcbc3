fruitlets:
  - id: 0
    center:
      x: -0.026252999999999999
      y: -0.11235299999999999
      z: 1.483649
    diameter_mm: 7.1079999999999997
    color: yellow
  - id: 1
    center:
      x: -0.031838999999999999
      y: -0.109079
      z: 1.470737
    diameter_mm: 8.0400000000000009
    color: purple
  - id: 2
    center:
      x: -0.0065189999999999996
      y: -0.115111
      z: 1.488102
    diameter_mm: 11.173999999999999
    color: teal
  - id: 3
    center:
      x: -0.026426000000000002
      y: -0.12465
      z: 1.483627
    diameter_mm: 10.048
    color: orange
tag:
  translation:
    x: -0.072706999999999994
    y: -0.141927
    z: 1.494758
  quaternion:
    w: 0.73532427702723824
    x: 0.67692852502507528
    y: 0.022113061000819122
    z: 0.024020661000889794
  family: tag36h11
  id: 1
  size_m: 0.027949999999999999
