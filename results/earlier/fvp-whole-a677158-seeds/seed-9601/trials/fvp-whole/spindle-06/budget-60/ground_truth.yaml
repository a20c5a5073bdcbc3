fruitlets:
  - id: 0
    center:
      x: -0.25614199999999998
      y: -0.122461
      z: 1.628504
    diameter_mm: 10.26
    color: orange
  - id: 1
    center:
      x: -0.24510100000000001
      y: -0.11605699999999999
      z: 1.619796
    diameter_mm: 9.1880000000000006
    color: teal
  - id: 2
    center:
      x: -0.24485100000000001
      y: -0.103905
      z: 1.641799
    diameter_mm: 12.071999999999999
    color: blue
  - id: 3
    center:
      x: -0.25654399999999999
      y: -0.122251
      z: 1.6475470000000001
    diameter_mm: 10.164
    color: yellow
  - id: 4
    center:
      x: -0.27072099999999999
      y: -0.121403
      z: 1.6335649999999999
    diameter_mm: 10.346
    color: red
  - id: 5
    center:
      x: -0.26149099999999997
      y: -0.12601100000000001
      z: 1.6141509999999999
    diameter_mm: 13.08
    color: purple
tag:
  translation:
    x: -0.20449899999999999
    y: -0.14457600000000001
    z: 1.629165
  quaternion:
    w: 0.67160040403050236
    x: 0.73553350903340642
    y: 0.065816714002989246
    z: 0.060095878002729419
  family: tag36h11
  id: 16
  size_m: 0.027949999999999999
