# Still more piles for the learned blocking judges: the third 1800 piles of blocking-train's seed
# (piles 3600..5399), about 27 min on two cores; train-blocking takes the three tables together.
name: blocking-train-3
piles: 1800
first_pile: 3600
objects: 12
classes: all
seed: 4040
hidden_target_share: 0.1
segmenters: [oracle, net]
model: datasets/models/pick.pt
score: 0.3
