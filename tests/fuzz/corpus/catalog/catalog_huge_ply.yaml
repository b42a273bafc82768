classes:
  - {name: a, id: 1, mesh: mesh_huge_count.ply, colour: [1, 0, 0]}
