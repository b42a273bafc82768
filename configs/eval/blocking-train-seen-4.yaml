# More piles for the network's blocking judge (datasets/models/blocking-net.json): piles
# 2700..3599 of blocking-train's seed, the learned masks alone; with blocking-train-seen.yaml
# and -2 the judge learns from 3600 piles (README).
name: blocking-train-seen-4
piles: 900
first_pile: 2700
objects: 12
classes: all
seed: 4040
hidden_target_share: 0.1
segmenters: [net]
