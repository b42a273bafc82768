# decisions-val-300 with the network's output partly replaced by the truth: what better
# masks (net+true-masks) or a better recall (net+missed) would be worth to the picks, and
# which part of the masks: where the object is seen (net+true-seen) or hidden (net+true-hidden).
name: decisions-val-300-ablation
piles: 300
objects: 12
classes: all
seed: 78
hidden_target_share: 0.1
segmenters: [net, net+true-masks, net+missed, net+true-masks+missed, net+true-seen, net+true-hidden, oracle]
# Learned blocking judges, both from the piles of blocking-train.yaml (docs/models.md,
# "The judges"); the paths are inside the data folder (PILEPICK_DATA_DIR or the source tree).
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
