camera: {width: 64, height: 48, fx: 60, fy: 60}
camera: {width: 32}
objects:
  - class: soda_can
    pose: {position: [0, 0, 0.061], quaternion: [1, 0, 0, 0]}
