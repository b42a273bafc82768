# The thesis experiment, full-shape side: learn full (amodal) masks of thesis-train.
# Make the data first: pilepick dataset generate --config configs/datagen/thesis-train.yaml --out data/thesis-train
name: full
dataset: data/thesis-train/coco_train.json
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 50
batch: 8
learning_rate: 0.002
weight_decay: 0.0001
seed: 1
model: datasets/models/full.pt
checkpoint: data/checkpoints/full.pt
