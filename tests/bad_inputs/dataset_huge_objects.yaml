name: x
objects: 100000
