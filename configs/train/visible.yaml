# The thesis experiment, visible side: the same images, visible masks only.
# Make the data first: pilepick dataset generate --config configs/datagen/thesis-train.yaml --out data/thesis-train
name: visible
dataset: data/thesis-train/coco_train.json
annotation: visible
input: rgbd
input_size: [320, 240]
width: 32
epochs: 18
batch: 8
learning_rate: 0.002
weight_decay: 0.0001
seed: 1
model: datasets/models/visible.pt
checkpoint: data/checkpoints/visible.pt
