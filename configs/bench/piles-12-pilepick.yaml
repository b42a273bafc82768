# piles-12's piles with pilepick's own policy and the learned masks alone: the loop's
# headline in a fortieth of the full bench's time (about 40 minutes on two cores).
name: piles-12
piles: 200
objects: 12
seed: 90210
hidden_target_share: 0.1
step_limit: 10
policies: [pilepick]
segmenters: [net]
