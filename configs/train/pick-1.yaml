# The first round of the model perception runs: full (amodal) masks learned from thesis-train
# and crowded-train together, starting from the thesis experiment's weights
# (configs/train/full.yaml). configs/train/pick.yaml goes on from here.
# Make the data first:
#   pilepick dataset generate --config configs/datagen/thesis-train.yaml --out data/thesis-train
#   pilepick dataset generate --config configs/datagen/crowded-train.yaml --out data/crowded-train
name: pick-1
dataset: [data/thesis-train/coco_train.json, data/crowded-train/coco_train.json]
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 10
batch: 8
learning_rate: 0.0005
weight_decay: 0.0001
seed: 1
init: datasets/models/full.pt
model: datasets/models/pick-1.pt
checkpoint: data/checkpoints/pick-1.pt
