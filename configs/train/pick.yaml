# The model perception runs (datasets/models/pick.pt): configs/train/pick-1.yaml's model tuned
# on 3000 crowded piles, crowded-train and crowded-train-2, so that it learns piles rather
# than its 1000 crowded images. Make the new data first:
#   pilepick dataset generate --config configs/datagen/crowded-train-2.yaml --out data/crowded-train-2
# The committed model ran its first epoch on a 6-epoch schedule and was then resumed to 3
# (its log holds both): `epochs: 3` alone gives a model of the same recipe, not the same bytes.
name: pick
dataset: [data/crowded-train/coco_train.json, data/crowded-train-2/coco_train.json]
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 3
batch: 8
learning_rate: 0.0003
weight_decay: 0.0001
seed: 2
init: datasets/models/pick-1.pt
model: datasets/models/pick.pt
checkpoint: data/checkpoints/pick.pt
