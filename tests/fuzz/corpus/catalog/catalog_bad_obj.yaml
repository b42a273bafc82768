classes:
  - {name: a, id: 1, mesh: mesh_bad_index.obj, colour: [1, 0, 0]}
