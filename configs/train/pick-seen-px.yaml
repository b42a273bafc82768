# pick-seen.pt whose seen head also looks at each RoI's input pixels (colour and depth at
# mask resolution), where touching objects meet: trained alone beside the frozen detector and
# full masks, from pick-seen's seen head, on the piles pick-seen learned from. Make the data first:
#   pilepick dataset generate --config configs/datagen/crowded-train-3.yaml --out data/crowded-train-3
name: pick-seen-px
dataset: [data/crowded-train-3/coco_train.json]
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 3
batch: 8
learning_rate: 0.001
weight_decay: 0.0001
seed: 5
seen_head: true
seen_head_only: true
seen_pixels: true
init: data/models/pick-seen.pt  # configs/train/pick-seen.yaml makes it
model: datasets/models/pick-seen-px.pt
checkpoint: data/checkpoints/pick-seen-px.pt
