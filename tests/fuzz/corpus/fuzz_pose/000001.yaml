translation: {x: 0.05, y: -0.34, z: 1.21}
quaternion: {w: 0.70, x: -0.71, y: 0.01, z: 0.0}
