classes:
  - {name: a, id: 1, shape: {type: box, size: [-0.1, 0.1, 0.1]}, colour: [1, 0, 0]}
