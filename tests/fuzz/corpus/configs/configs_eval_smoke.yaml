# A small version for CI: 4 piles of 8 objects, ground-truth masks, the learned blocking judge.
name: smoke
piles: 4
objects: 8
classes: all
seed: 5
hidden_target_share: 0.25
segmenters: [oracle]
blocking_models: {oracle: datasets/models/blocking-oracle.json}
