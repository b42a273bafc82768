# The Decision-maker Accuracy Tool at the thesis's scale: 100 piles of 12 objects, a random
# target each (a tenth of them a class that is fully hidden, when a pile has one), with the
# ground-truth masks and with the learned model side by side.
name: thesis-test
piles: 100
objects: 12
classes: all
seed: 2024
hidden_target_share: 0.1
segmenters: [oracle, net]
# Learned blocking judges, both from the piles of blocking-train.yaml (docs/models.md,
# "The judges"); the paths are inside the data folder (PILEPICK_DATA_DIR or the source tree).
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
