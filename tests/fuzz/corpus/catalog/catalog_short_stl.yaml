classes:
  - {name: a, id: 1, mesh: mesh_short.stl, colour: [1, 0, 0]}
