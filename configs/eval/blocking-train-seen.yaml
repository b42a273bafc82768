# The piles the network's blocking judge (datasets/models/blocking-net.json) learned from
# for pick-seen-px.pt (and pick-seen.pt before it): the first 900 of blocking-train's seed, the learned masks alone
# (`eval-decisions --pairs --scenes`, then train-blocking, then train-picks: README).
name: blocking-train-seen
piles: 900
objects: 12
classes: all
seed: 4040
hidden_target_share: 0.1
segmenters: [net]
