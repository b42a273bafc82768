# Piles to tune the decision-maker's thresholds on, drawn with another seed than
# thesis-test so the figures reported on thesis-test stay unseen while tuning.
name: decisions-val
piles: 100
objects: 12
classes: all
seed: 77
hidden_target_share: 0.1
segmenters: [oracle]
# Learned blocking judges, both from the piles of blocking-train.yaml (docs/models.md,
# "The judges"); the paths are inside the data folder (PILEPICK_DATA_DIR or the source tree).
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
