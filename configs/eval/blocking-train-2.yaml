# More piles for the learned blocking judges: the next 1800 piles of blocking-train's seed
# (piles 1800..3599), about 27 min on two cores; train-blocking takes both tables together.
name: blocking-train-2
piles: 1800
first_pile: 1800
objects: 12
classes: all
seed: 4040
hidden_target_share: 0.1
segmenters: [oracle, net]
# No `score`: perception's own, so the pairs are measured among the segments they will be
# decided with; train-blocking --min-score picks the pairs the judge learns from.
