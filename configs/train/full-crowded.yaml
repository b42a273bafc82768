# The full-shape model fine-tuned on crowded piles (12 objects, as in thesis-test and the
# decision piles), from the weights trained on thesis-train.
# Make the data first: pilepick dataset generate --config configs/datagen/crowded-train.yaml --out data/crowded-train
name: full-crowded
dataset: data/crowded-train/coco_train.json
init: datasets/models/full.pt
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 12
batch: 8
learning_rate: 0.0005
weight_decay: 0.0001
seed: 3
model: data/models/full-crowded.pt
checkpoint: data/checkpoints/full-crowded.pt
