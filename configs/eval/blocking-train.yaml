# The piles the learned blocking judges learn from (`eval-decisions --pairs`, then
# `train-blocking`): another seed than the tuning piles (decisions-val*) and thesis-test.
# A run of 1800 piles takes about 25 min on two cores; `--first-pile` and `--piles` run
# the config in parts, and train-blocking takes their tables together. The committed judges
# learned from piles 0..3599: the oracle's from two runs of 1800 (--first-pile 0, 1800),
# the network's from four of 900 of its own masks (--first-pile 0, 900, 1800, 2700 with
# --piles 900; its rows are the `net` ones).
name: blocking-train
piles: 1800
objects: 12
classes: all
seed: 4040
hidden_target_share: 0.1
segmenters: [oracle, net]
# No `score`: perception's own, so the pairs are measured among the segments they will be
# decided with; train-blocking --min-score picks the pairs the judge learns from.
