classes:
  - {name: a, id: 1, shape: {type: teapot}, colour: [1, 0, 0]}
