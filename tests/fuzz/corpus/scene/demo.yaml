# The default scene: 12 objects of 12 classes in the reference bin, placed by hand.
# The tuna can lies under the cereal box, hidden entirely; the chips can, the mint
# box, the cereal box and the bowl are partly covered by what rests on them.
# Poses: position in metres, quaternion [w, x, y, z]; local z is each object's axis.
seed: 1
bin:
  inner_size: [0.40, 0.30]
  wall_height: 0.15
  wall_thickness: 0.01
camera:
  width: 640
  height: 480
  fx: 615
  fy: 615
  cx: 320
  cy: 240
  near: 0.3
  far: 1.5
  pose: {position: [0.0, -0.05, 0.60], look_at: [0.0, 0.0, 0.0]}
objects:
  - class: chips_can        # lying along x at the back
    pose: {position: [0.0, 0.11, 0.0375], quaternion: [0.7071068, 0, 0.7071068, 0]}
  - class: soda_can         # lying across the chips can
    pose: {position: [-0.05, 0.087, 0.108], quaternion: [0.7071068, 0.7071068, 0, 0]}
  - class: energy_drink_can # on the chips can, over the mint box
    pose: {position: [0.07, 0.11, 0.1015], quaternion: [0.7071068, 0, 0.7071068, 0]}
  - class: mint_box
    pose: {position: [0.165, 0.10, 0.0105], quaternion: [0.7071068, 0, 0, 0.7071068]}
  - class: tuna_can         # hidden under the cereal box
    pose: {position: [-0.12, -0.04, 0.0175], quaternion: [1, 0, 0, 0]}
  - class: cereal_box       # lying flat on the tuna can
    pose: {position: [-0.105, -0.04, 0.06], quaternion: [0.5, 0.5, 0.5, 0.5]}
  - class: sponge           # on the cereal box
    pose: {position: [-0.16, -0.045, 0.105], quaternion: [0.7071068, 0, 0, 0.7071068]}
  - class: mug              # on its side on the cereal box
    pose: {position: [-0.068, -0.02, 0.126], quaternion: [0.7071068, 0.7071068, 0, 0]}
  - class: bowl
    pose: {position: [0.115, -0.05, 0.0275], quaternion: [1, 0, 0, 0]}
  - class: cup              # standing in the bowl
    pose: {position: [0.115, -0.05, 0.049], quaternion: [1, 0, 0, 0]}
  - class: toothpaste_box   # lying along the front wall
    pose: {position: [-0.09, -0.128, 0.0225], quaternion: [0.7071068, 0, 0.7071068, 0]}
  - class: shampoo_bottle   # standing between the cereal box and the bowl
    pose: {position: [0.01, -0.03, 0.095], quaternion: [0.7071068, 0, 0, 0.7071068]}
