# unseen-200 seen through the camera's Kinect-like depth noise (its reference parameters):
# the same piles, each with a noise seed of its own.
name: unseen-200-noisy
piles: 200
objects: 12
classes: all
seed: 52177
hidden_target_share: 0.1
segmenters: [oracle, net]
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
noise: {}
