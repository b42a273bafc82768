# The piles the learned blocking judges learn from (`eval-decisions --pairs`, then
# `train-blocking`): another seed than the tuning piles (decisions-val*) and thesis-test.
# About 25 min on two cores; `first_pile` splits it into runs (train-blocking takes their
# tables together).
name: blocking-train
piles: 1800
objects: 12
classes: all
seed: 4040
hidden_target_share: 0.1
segmenters: [oracle, net]
# No `score`: perception's own, so the pairs are measured among the segments they will be
# decided with; train-blocking --min-score picks the pairs the judge learns from.
