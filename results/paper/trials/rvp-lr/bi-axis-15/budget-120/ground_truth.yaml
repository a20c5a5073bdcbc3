fruitlets:
  - id: 0
    center:
      x: 0.021812000000000002
      y: -0.167461
      z: 1.412075
    diameter_mm: 11.474
    color: blue
  - id: 1
    center:
      x: 0.019954
      y: -0.176899
      z: 1.4401980000000001
    diameter_mm: 11.577999999999999
    color: yellow
  - id: 2
    center:
      x: 0.040964
      y: -0.166958
      z: 1.4082669999999999
    diameter_mm: 9.0019999999999989
    color: teal
tag:
  translation:
    x: 0.088501999999999997
    y: -0.20031099999999999
    z: 1.427084
  quaternion:
    w: 0.71354216408873794
    x: 0.69582215208653408
    y: 0.057100500007101172
    z: 0.058554638007282001
  family: tag36h11
  id: 14
  size_m: 0.027949999999999999
