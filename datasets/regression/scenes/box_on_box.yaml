# Regression frame: a toothpaste box lying across a cereal box lying flat, 160 x 120.
seed: 1
bin:
  inner_size: [0.40, 0.30]
  wall_height: 0.15
  wall_thickness: 0.01
camera:
  width: 160
  height: 120
  fx: 153.75
  fy: 153.75
  cx: 80
  cy: 60
  pose: {position: [0.02, -0.03, 0.60], look_at: [0.0, 0.0, 0.0]}
objects:
  - class: cereal_box
    pose: {position: [0.0, 0.0, 0.025], quaternion: [0.7071068, 0.7071068, 0, 0]}
  - class: toothpaste_box
    pose: {position: [0.01, 0.02, 0.0715], quaternion: [0.5, 0.5, 0.5, 0.5]}
