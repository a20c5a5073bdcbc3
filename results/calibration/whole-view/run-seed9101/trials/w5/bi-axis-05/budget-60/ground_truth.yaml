fruitlets:
  - id: 0
    center:
      x: -0.381693
      y: -0.21551200000000001
      z: 1.2443839999999999
    diameter_mm: 7.4339999999999993
    color: purple
  - id: 1
    center:
      x: -0.36636200000000002
      y: -0.225879
      z: 1.2405109999999999
    diameter_mm: 10.234
    color: orange
  - id: 2
    center:
      x: -0.36058000000000001
      y: -0.239396
      z: 1.258902
    diameter_mm: 13.616
    color: teal
  - id: 3
    center:
      x: -0.38855400000000001
      y: -0.214561
      z: 1.2690030000000001
    diameter_mm: 13.02
    color: red
  - id: 4
    center:
      x: -0.39206600000000003
      y: -0.20372699999999999
      z: 1.242799
    diameter_mm: 10.882
    color: yellow
tag:
  translation:
    x: -0.43435000000000001
    y: -0.24016299999999999
    z: 1.248866
  quaternion:
    w: 0.68120452923554331
    x: 0.73147578625292609
    y: -0.021997614007606227
    z: -0.020485811007083479
  family: tag36h11
  id: 12
  size_m: 0.027949999999999999
