fruitlets:
  - id: 0
    center:
      x: 0.093765000000000001
      y: -0.101567
      z: 1.164304
    diameter_mm: 12.714
    color: yellow
  - id: 1
    center:
      x: 0.080190999999999998
      y: -0.10853599999999999
      z: 1.175908
    diameter_mm: 9.8179999999999996
    color: blue
  - id: 2
    center:
      x: 0.091177999999999995
      y: -0.08412
      z: 1.1592519999999999
    diameter_mm: 12.106
    color: red
  - id: 3
    center:
      x: 0.100451
      y: -0.075632000000000005
      z: 1.167295
    diameter_mm: 11.965999999999999
    color: purple
  - id: 4
    center:
      x: 0.117844
      y: -0.093931000000000001
      z: 1.1718150000000001
    diameter_mm: 12.396000000000001
    color: orange
  - id: 5
    center:
      x: 0.091897000000000006
      y: -0.11292099999999999
      z: 1.180666
    diameter_mm: 11.693999999999999
    color: teal
tag:
  translation:
    x: 0.032818
    y: -0.11156000000000001
    z: 1.154541
  quaternion:
    w: 0.71788272793270269
    x: 0.69615849993473911
    y: 0.0019357669998185327
    z: 0.0019961739998128692
  family: tag36h11
  id: 1
  size_m: 0.027949999999999999
