# Piles to tune on that hold what dropped piles rarely do: objects standing, nested in a
# bowl, mug or cup, stacked on a flat box, or leaning on a wall. A seed of its own.
name: decisions-tune-arranged
piles: 200
objects: 12
classes: all
seed: 3131
hidden_target_share: 0.1
segmenters: [oracle, net]
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
arrangements: {upright: 0.15, nested: 0.15, stacked: 0.1, leaning: 0.05}
noise: {}
