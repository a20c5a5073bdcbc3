fruitlets:
  - id: 0
    center:
      x: -0.207842
      y: -0.064468999999999999
      z: 1.313115
    diameter_mm: 8.2900000000000009
    color: yellow
  - id: 1
    center:
      x: -0.210808
      y: -0.090690000000000007
      z: 1.311569
    diameter_mm: 12.279999999999999
    color: red
  - id: 2
    center:
      x: -0.220856
      y: -0.059829
      z: 1.3152250000000001
    diameter_mm: 7.5259999999999998
    color: teal
tag:
  translation:
    x: -0.166217
    y: -0.089226
    z: 1.286591
  quaternion:
    w: 0.69053874713785435
    x: 0.72005613414374703
    y: 0.04935071900985203
    z: 0.04732767600944817
  family: tag36h11
  id: 8
  size_m: 0.027949999999999999
