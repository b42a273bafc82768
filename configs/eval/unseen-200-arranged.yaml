# unseen-200's seed with piles as people leave them: a share of the objects standing,
# nested in a bowl, mug or cup, stacked on a flat box, or leaning on a wall.
name: unseen-200-arranged
piles: 200
objects: 12
classes: all
seed: 52177
hidden_target_share: 0.1
segmenters: [oracle, net]
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
arrangements: {upright: 0.15, nested: 0.15, stacked: 0.1, leaning: 0.05}
