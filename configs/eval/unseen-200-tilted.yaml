# unseen-200 seen from the default camera tilted up to 15 degrees towards a random side:
# the same piles, a camera that is not quite plumb.
name: unseen-200-tilted
piles: 200
objects: 12
classes: all
seed: 52177
hidden_target_share: 0.1
segmenters: [oracle, net]
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
camera_max_tilt_deg: 15
