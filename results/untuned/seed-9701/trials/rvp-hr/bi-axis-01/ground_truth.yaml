fruitlets:
  - id: 0
    center:
      x: -0.103878
      y: -0.103509
      z: 1.5105580000000001
    diameter_mm: 12.125999999999999
    color: orange
  - id: 1
    center:
      x: -0.096926999999999999
      y: -0.114356
      z: 1.5196050000000001
    diameter_mm: 10.196
    color: blue
  - id: 2
    center:
      x: -0.107503
      y: -0.116123
      z: 1.5297780000000001
    diameter_mm: 9.3019999999999996
    color: red
  - id: 3
    center:
      x: -0.121166
      y: -0.11317199999999999
      z: 1.522079
    diameter_mm: 8.7139999999999986
    color: teal
  - id: 4
    center:
      x: -0.127884
      y: -0.093391000000000002
      z: 1.513633
    diameter_mm: 13.044
    color: purple
  - id: 5
    center:
      x: -0.101925
      y: -0.087386000000000005
      z: 1.5137069999999999
    diameter_mm: 12.763999999999999
    color: yellow
tag:
  translation:
    x: -0.16114300000000001
    y: -0.12005
    z: 1.494713
  quaternion:
    w: 0.72731700832484836
    x: 0.68136287130432371
    y: -0.056188861025096182
    z: -0.059978487026788763
  family: tag36h11
  id: 10
  size_m: 0.027949999999999999
