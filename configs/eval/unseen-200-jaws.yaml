# unseen-200 decided for the hand without its suction cup (configs/gripper-jaws.yaml):
# what the cup is worth on piles no change was tuned on.
name: unseen-200-jaws
piles: 200
objects: 12
classes: all
seed: 52177
hidden_target_share: 0.1
segmenters: [oracle, net]
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
gripper: configs/gripper-jaws.yaml
