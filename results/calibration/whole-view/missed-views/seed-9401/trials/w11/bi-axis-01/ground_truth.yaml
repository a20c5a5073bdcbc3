fruitlets:
  - id: 0
    center:
      x: -0.23349900000000001
      y: -0.35911700000000002
      z: 1.3213760000000001
    diameter_mm: 10.096
    color: yellow
  - id: 1
    center:
      x: -0.22944700000000001
      y: -0.37890699999999999
      z: 1.3297319999999999
    diameter_mm: 12.596
    color: blue
  - id: 2
    center:
      x: -0.23568
      y: -0.35683799999999999
      z: 1.339556
    diameter_mm: 13.224
    color: orange
  - id: 3
    center:
      x: -0.237404
      y: -0.34203
      z: 1.326438
    diameter_mm: 12.380000000000001
    color: teal
  - id: 4
    center:
      x: -0.217082
      y: -0.35145199999999999
      z: 1.3154440000000001
    diameter_mm: 12.352
    color: red
tag:
  translation:
    x: -0.29216700000000001
    y: -0.37918299999999999
    z: 1.336635
  quaternion:
    w: 0.69705768838550641
    x: 0.71171023639361031
    y: -0.062196309034397573
    z: -0.060915824033689406
  family: tag36h11
  id: 15
  size_m: 0.027949999999999999
