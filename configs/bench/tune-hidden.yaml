# Piles to tune the search for a hidden target on: piles-12's configuration with a seed of
# its own and the target fully hidden at the start of every episode (a tenth of piles-12's).
name: tune-hidden
piles: 20
objects: 12
seed: 4712
hidden_target_share: 1.0
step_limit: 10
policies: [pilepick]
segmenters: [net]
