# The built-in object classes: household items sized like the real ones (metres).
# Each shape is a closed mesh centred on its bounding box, local z along its axis.
# Ids are stable: datasets and trained models refer to them.
# A user class may give `mesh: file.obj|.ply|.stl` (relative to this file) and
# `mesh_scale` instead of `shape`.
classes:
  - name: chips_can
    id: 1
    shape: {type: cylinder, radius: 0.0375, height: 0.23}
    colour: [0.72, 0.07, 0.07]
    label: {pattern: band, colour: [0.95, 0.80, 0.15], from: 0.3, to: 0.7}
  - name: soda_can
    id: 2
    shape: {type: cylinder, radius: 0.033, height: 0.122}
    colour: [0.78, 0.79, 0.82]
    label: {pattern: sectors, colour: [0.80, 0.05, 0.10], from: 0.1, to: 0.9, count: 8}
  - name: energy_drink_can
    id: 3
    shape: {type: cylinder, radius: 0.0265, height: 0.168}
    colour: [0.06, 0.10, 0.42]
    label: {pattern: stripes, colour: [0.70, 0.74, 0.78], count: 7}
  - name: tuna_can
    id: 4
    shape: {type: cylinder, radius: 0.043, height: 0.035}
    colour: [0.78, 0.70, 0.50]
    label: {pattern: band, colour: [0.10, 0.30, 0.70], from: 0.2, to: 0.8}
  - name: bowl
    id: 5
    shape: {type: vessel, bottom_radius: 0.04, top_radius: 0.08, height: 0.055, wall: 0.004, rounding: 0.8}
    colour: [0.92, 0.92, 0.86]
    label: {pattern: split, colour: [0.20, 0.35, 0.75], from: 0.85}
  - name: mug
    id: 6
    shape: {type: mug, radius: 0.041, height: 0.095, wall: 0.005, handle_arc: 0.028, handle_tube: 0.006}
    colour: [0.15, 0.50, 0.25]
    label: {pattern: dots, colour: [0.95, 0.95, 0.95], count: 8}
  - name: cup
    id: 7
    shape: {type: vessel, bottom_radius: 0.028, top_radius: 0.040, height: 0.09, wall: 0.003, rounding: 0}
    colour: [0.96, 0.96, 0.96]
    label: {pattern: band, colour: [0.85, 0.42, 0.08], from: 0.35, to: 0.65}
  - name: mint_box
    id: 8
    shape: {type: box, size: [0.095, 0.061, 0.021]}
    colour: [0.88, 0.86, 0.80]
    label: {pattern: checker, colour: [0.75, 0.08, 0.12], count: 6}
  - name: cereal_box
    id: 9
    shape: {type: box, size: [0.13, 0.05, 0.18]}
    colour: [0.95, 0.55, 0.10]
    label: {pattern: stripes, colour: [0.98, 0.95, 0.85], count: 3}
  - name: toothpaste_box
    id: 10
    shape: {type: box, size: [0.045, 0.038, 0.19]}
    colour: [0.97, 0.97, 0.97]
    label: {pattern: band, colour: [0.85, 0.10, 0.10], from: 0.15, to: 0.6}
  - name: shampoo_bottle
    id: 11
    shape: {type: bottle, radius: 0.032, height: 0.19, neck_radius: 0.012, neck_height: 0.025, flatten: 0.6}
    colour: [0.52, 0.22, 0.62]
    label: {pattern: split, colour: [0.95, 0.95, 0.95], from: 0.88}
  - name: sponge
    id: 12
    shape: {type: box, size: [0.11, 0.07, 0.04]}
    colour: [0.96, 0.86, 0.25]
    label: {pattern: split, colour: [0.10, 0.50, 0.20], from: 0.7}
  - name: spray_bottle
    id: 13
    shape: {type: spray_bottle, radius: 0.035, height: 0.17, neck_radius: 0.013, neck_height: 0.03, flatten: 0.8, head: [0.07, 0.03, 0.045]}
    colour: [0.55, 0.75, 0.90]
    label: {pattern: split, colour: [0.95, 0.95, 0.95], from: 0.78}
