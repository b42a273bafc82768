classes:
  - {name: a, id: 1, mesh: mesh_xyz_apart.ply, colour: [1, 0, 0]}
