classes:
  - {name: a, id: 1, mesh: mesh_nan.obj, colour: [1, 0, 0]}
