# The loop's benchmark: 200 piles of 12 objects of a seed no tuning has used, random
# targets, a tenth of them fully hidden at the start; every policy with the learned and
# the true masks, on the same piles and seeds.
name: piles-12
piles: 200
objects: 12
seed: 90210
hidden_target_share: 0.1
step_limit: 10
policies: [pilepick, thresholds, random, largest-first, highest-first]
segmenters: [net, oracle]
