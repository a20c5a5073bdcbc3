fruitlets:
  - id: 0
    center:
      x: 0.21177199999999999
      y: -0.15481300000000001
      z: 1.182436
    diameter_mm: 10.186
    color: blue
  - id: 1
    center:
      x: 0.205124
      y: -0.16006500000000001
      z: 1.1908289999999999
    diameter_mm: 9.952
    color: red
  - id: 2
    center:
      x: 0.20338500000000001
      y: -0.139483
      z: 1.187656
    diameter_mm: 7.8759999999999994
    color: teal
  - id: 3
    center:
      x: 0.23679600000000001
      y: -0.153535
      z: 1.174774
    diameter_mm: 11.862
    color: yellow
  - id: 4
    center:
      x: 0.22501199999999999
      y: -0.15901799999999999
      z: 1.189246
    diameter_mm: 13.858000000000001
    color: orange
tag:
  translation:
    x: 0.165267
    y: -0.18134400000000001
    z: 1.187797
  quaternion:
    w: 0.73208090799863212
    x: 0.68111095399872712
    y: 0.0082139169999846506
    z: 0.0088285929999835002
  family: tag36h11
  id: 9
  size_m: 0.027949999999999999
