fruitlets:
  - id: 0
    center:
      x: 0.137321
      y: -0.23668800000000001
      z: 1.4201220000000001
    diameter_mm: 13.756
    color: orange
  - id: 1
    center:
      x: 0.122918
      y: -0.24166000000000001
      z: 1.423179
    diameter_mm: 10.198
    color: yellow
  - id: 2
    center:
      x: 0.12756400000000001
      y: -0.229547
      z: 1.4106240000000001
    diameter_mm: 9.3620000000000001
    color: red
  - id: 3
    center:
      x: 0.13620699999999999
      y: -0.21478700000000001
      z: 1.412738
    diameter_mm: 12.437999999999999
    color: blue
  - id: 4
    center:
      x: 0.145066
      y: -0.23167299999999999
      z: 1.4374579999999999
    diameter_mm: 10.444000000000001
    color: teal
  - id: 5
    center:
      x: 0.133657
      y: -0.23360600000000001
      z: 1.433978
    diameter_mm: 7.0780000000000003
    color: purple
tag:
  translation:
    x: 0.186893
    y: -0.25006699999999998
    z: 1.435794
  quaternion:
    w: 0.6812505170173152
    x: 0.72772880801849615
    y: 0.05798389100147374
    z: 0.054280599001379611
  family: tag36h11
  id: 14
  size_m: 0.027949999999999999
