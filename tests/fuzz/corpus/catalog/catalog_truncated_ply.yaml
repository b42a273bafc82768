classes:
  - {name: a, id: 1, mesh: mesh_truncated.ply, colour: [1, 0, 0]}
