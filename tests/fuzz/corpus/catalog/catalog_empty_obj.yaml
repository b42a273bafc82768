classes:
  - {name: a, id: 1, mesh: mesh_empty.obj, colour: [1, 0, 0]}
