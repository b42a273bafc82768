classes:
  - {name: a, id: 1, shape: {type: cylinder, radius: .nan, height: 0.1}, colour: [1, 0, 0]}
