# A few episodes for CI: the loop end to end on small piles, two policies side by side.
name: smoke
piles: 3
objects: 6
seed: 31337
hidden_target_share: 0.1
step_limit: 4
policies: [pilepick, largest-first]
segmenters: [oracle]
