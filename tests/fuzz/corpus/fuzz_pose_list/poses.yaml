poses:
  - {translation: {x: 0.1, y: -0.35, z: 1.2}, quaternion: {w: 0.7071067811865476, x: -0.7071067811865476, y: 0, z: 0}}
  - {translation: {x: 0.15, y: -0.34, z: 1.2}, quaternion: {w: 1, x: 0, y: 0, z: 0}}
