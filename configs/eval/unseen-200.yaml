# The reporting set: 200 piles of the thesis-test configuration with a seed no change was
# ever tuned on. Its misses are not looked at while changing the code; run it to report,
# not to tune (the tuning piles are decisions-val-300's and blocking-train's).
name: unseen-200
piles: 200
objects: 12
classes: all
seed: 52177
hidden_target_share: 0.1
segmenters: [oracle, net]
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
