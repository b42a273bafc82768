# The piles the learned blocking judges learn from (`eval-decisions --pairs`, then
# `train-blocking`): another seed than the tuning piles (decisions-val*) and thesis-test.
name: blocking-train
piles: 600
objects: 12
classes: all
seed: 4040
hidden_target_share: 0.1
segmenters: [oracle, net]
model: datasets/models/pick.pt
score: 0.3
