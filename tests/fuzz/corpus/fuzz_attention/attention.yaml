center: {x: 0.0, y: 0.0, z: 1.2}
radius: 0.06
