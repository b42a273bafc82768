classes:
  - {name: a, id: 1, mesh: missing.obj, colour: [1, 0, 0]}
