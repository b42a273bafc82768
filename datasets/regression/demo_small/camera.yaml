width: 160
height: 120
fx: 153.75
fy: 153.75
cx: 80
cy: 60
near: 0.3
far: 1.5
pose:
  position: [0, -0.05, 0.6]
  quaternion: [-0.0415586438, 0.999136066, 0, 0]
