# decisions-val-300's piles, each seen from the default camera tilted up to 10 degrees from
# straight down towards a random side: what a camera that is not quite plumb costs the picks.
name: decisions-val-300-tilted
piles: 300
objects: 12
classes: all
seed: 78
hidden_target_share: 0.1
camera_max_tilt_deg: 10
segmenters: [net]
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
