fruitlets:
  - id: 0
    center:
      x: 0.256525
      y: -0.14641999999999999
      z: 1.335075
    diameter_mm: 8.6940000000000008
    color: orange
  - id: 1
    center:
      x: 0.25460700000000003
      y: -0.13854900000000001
      z: 1.3479859999999999
    diameter_mm: 10.972000000000001
    color: purple
  - id: 2
    center:
      x: 0.260573
      y: -0.12822600000000001
      z: 1.3300110000000001
    diameter_mm: 10.166
    color: yellow
  - id: 3
    center:
      x: 0.26905899999999999
      y: -0.15431800000000001
      z: 1.345048
    diameter_mm: 9.202
    color: red
tag:
  translation:
    x: 0.205315
    y: -0.16458
    z: 1.346665
  quaternion:
    w: 0.72135661997815603
    x: 0.69255189297902853
    y: -0.0028133819999148066
    z: -0.0029303969999112632
  family: tag36h11
  id: 10
  size_m: 0.027949999999999999
