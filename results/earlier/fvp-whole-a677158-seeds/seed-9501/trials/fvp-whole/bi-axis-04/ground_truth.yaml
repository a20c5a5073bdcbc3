fruitlets:
  - id: 0
    center:
      x: -0.0023059999999999999
      y: -0.13550499999999999
      z: 1.3762540000000001
    diameter_mm: 7.2080000000000002
    color: yellow
  - id: 1
    center:
      x: -0.019927
      y: -0.135412
      z: 1.367469
    diameter_mm: 12.023999999999999
    color: teal
  - id: 2
    center:
      x: -0.0010139999999999999
      y: -0.119246
      z: 1.3805639999999999
    diameter_mm: 9.016
    color: orange
  - id: 3
    center:
      x: 0.013141
      y: -0.130274
      z: 1.3844460000000001
    diameter_mm: 10.982000000000001
    color: purple
  - id: 4
    center:
      x: 0.0076680000000000003
      y: -0.143035
      z: 1.3863209999999999
    diameter_mm: 9.0099999999999998
    color: red
  - id: 5
    center:
      x: -0.010475
      y: -0.152194
      z: 1.3766989999999999
    diameter_mm: 13.196
    color: blue
tag:
  translation:
    x: 0.047827000000000001
    y: -0.15792500000000001
    z: 1.393192
  quaternion:
    w: 0.72660778888459909
    x: 0.68065859789189698
    y: 0.063931721989846299
    z: 0.068247557989160837
  family: tag36h11
  id: 8
  size_m: 0.027949999999999999
