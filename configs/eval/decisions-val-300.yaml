# The tuning piles, three times as many: 100 piles carry about +-7 points of noise on the
# correct-object rate, 300 about +-4. Another seed than decisions-val and thesis-test.
name: decisions-val-300
piles: 300
objects: 12
classes: all
seed: 78
hidden_target_share: 0.1
segmenters: [oracle, net]
# Learned blocking judges, both from the piles of blocking-train.yaml (docs/models.md,
# "The judges"); the paths are inside the data folder (PILEPICK_DATA_DIR or the source tree).
blocking_models: {oracle: datasets/models/blocking-oracle.json, net: datasets/models/blocking-net.json}
