name: x
split: train
piles: 3
objects: 6
classes: all
seed: 7
camera: {near: 0.7}
