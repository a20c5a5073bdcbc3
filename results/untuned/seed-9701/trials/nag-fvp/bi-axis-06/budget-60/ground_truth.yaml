fruitlets:
  - id: 0
    center:
      x: -0.15255199999999999
      y: -0.229825
      z: 1.3960779999999999
    diameter_mm: 13.58
    color: yellow
  - id: 1
    center:
      x: -0.153086
      y: -0.21459700000000001
      z: 1.400212
    diameter_mm: 10.751999999999999
    color: teal
  - id: 2
    center:
      x: -0.13411699999999999
      y: -0.236593
      z: 1.411386
    diameter_mm: 13.686
    color: orange
  - id: 3
    center:
      x: -0.167987
      y: -0.23499999999999999
      z: 1.391022
    diameter_mm: 9.6080000000000005
    color: purple
tag:
  translation:
    x: -0.20558899999999999
    y: -0.25536199999999998
    z: 1.3873009999999999
  quaternion:
    w: 0.68823158897130532
    x: 0.72546959396975319
    y: 0.0040489479998311881
    z: 0.0038411179998398531
  family: tag36h11
  id: 9
  size_m: 0.027949999999999999
