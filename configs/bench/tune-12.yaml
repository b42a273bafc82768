# Piles to tune the loop on: the configuration of piles-12 with a seed of its own, so that
# piles-12 stays unseen by every change made while looking at these.
name: tune-12
piles: 40
objects: 12
seed: 4711
hidden_target_share: 0.1
step_limit: 10
policies: [pilepick]
segmenters: [net, oracle]
