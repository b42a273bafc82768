width: 64
height: 48
fx: 60
fy: 60
cx: 32
cy: 24
near: 0.3
far: 1.5
pose:
  position: [0, 0, 0.6]
  quaternion: [0, 1, 0, 0]
