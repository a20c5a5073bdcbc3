fruitlets:
  - id: 0
    center:
      x: -0.285076
      y: -0.12425600000000001
      z: 1.4935339999999999
    diameter_mm: 13.164
    color: orange
  - id: 1
    center:
      x: -0.26641799999999999
      y: -0.100885
      z: 1.49017
    diameter_mm: 7.25
    color: teal
  - id: 2
    center:
      x: -0.292263
      y: -0.1179
      z: 1.505698
    diameter_mm: 11.875999999999999
    color: blue
tag:
  translation:
    x: -0.229633
    y: -0.134682
    z: 1.4978990000000001
  quaternion:
    w: 0.73582349441855088
    x: 0.67597699938450906
    y: -0.027220196015483384
    z: -0.029630091016854179
  family: tag36h11
  id: 8
  size_m: 0.027949999999999999
