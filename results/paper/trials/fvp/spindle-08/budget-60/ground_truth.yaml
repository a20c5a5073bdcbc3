fruitlets:
  - id: 0
    center:
      x: 0.024743000000000001
      y: -0.104585
      z: 1.330802
    diameter_mm: 8.266
    color: red
  - id: 1
    center:
      x: 0.041732999999999999
      y: -0.098919999999999994
      z: 1.3453759999999999
    diameter_mm: 10.628
    color: orange
  - id: 2
    center:
      x: 0.029083999999999999
      y: -0.111022
      z: 1.343099
    diameter_mm: 13.696
    color: blue
  - id: 3
    center:
      x: 0.012041
      y: -0.12681200000000001
      z: 1.3459970000000001
    diameter_mm: 12.6
    color: yellow
  - id: 4
    center:
      x: 0.016219999999999998
      y: -0.114693
      z: 1.328287
    diameter_mm: 11.304
    color: teal
  - id: 5
    center:
      x: 0.022759999999999999
      y: -0.095307000000000003
      z: 1.321637
    diameter_mm: 11.469999999999999
    color: purple
tag:
  translation:
    x: 0.088192000000000006
    y: -0.13594700000000001
    z: 1.351329
  quaternion:
    w: 0.69965538015253959
    x: 0.71241958315532217
    y: -0.038690088008435236
    z: -0.037996890008284115
  family: tag36h11
  id: 20
  size_m: 0.027949999999999999
