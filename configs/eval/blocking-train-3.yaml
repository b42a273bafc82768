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
# No `score`: perception's own, so the pairs are measured among the segments they will be
# decided with; train-blocking --min-score picks the pairs the judge learns from.
