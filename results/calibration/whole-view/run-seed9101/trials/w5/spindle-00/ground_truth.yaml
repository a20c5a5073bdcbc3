fruitlets:
  - id: 0
    center:
      x: -0.244757
      y: -0.12941
      z: 1.401251
    diameter_mm: 8.766
    color: teal
  - id: 1
    center:
      x: -0.248275
      y: -0.124511
      z: 1.413392
    diameter_mm: 8.282
    color: red
  - id: 2
    center:
      x: -0.26466299999999998
      y: -0.13203300000000001
      z: 1.4067149999999999
    diameter_mm: 10.83
    color: orange
  - id: 3
    center:
      x: -0.262436
      y: -0.120669
      z: 1.3904160000000001
    diameter_mm: 12.116
    color: blue
  - id: 4
    center:
      x: -0.24438699999999999
      y: -0.114484
      z: 1.396609
    diameter_mm: 7.8440000000000003
    color: purple
tag:
  translation:
    x: -0.30160399999999998
    y: -0.14359
    z: 1.3740889999999999
  quaternion:
    w: 0.68814593470277363
    x: 0.7194470756892537
    y: 0.067987249970634697
    z: 0.065029313971912306
  family: tag36h11
  id: 1
  size_m: 0.027949999999999999
