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
noise:
  enabled: true
  axial_a: 0.0012
  axial_b: 0.0019
  axial_z0: 0.4
  lateral_px: 0.8
  edge_threshold: 0.01
  edge_dropout: 0.5
  seed: 3
