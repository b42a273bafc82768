camera: {width: 64, height: 48, fx: 60, fy: 60, [0, 0]: 1}
objects: []
