classes:
  - {name: a, id: 1, mesh: a_folder.obj, colour: [1, 0, 0]}
