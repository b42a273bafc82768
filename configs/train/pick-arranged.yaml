# pick-seen-px.pt tuned, whole, on piles as people leave them (a share of the objects
# standing, nested, stacked or leaning; half the images through the depth noise). Make the
# data first:
#   pilepick dataset generate --config configs/datagen/arranged-train.yaml --out data/arranged-train
name: pick-arranged
dataset: [data/arranged-train/coco_train.json]
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 3
batch: 8
learning_rate: 0.0003
weight_decay: 0.0001
seed: 6
seen_head: true
seen_pixels: true
init: datasets/models/pick-seen-px.pt
model: datasets/models/pick-arranged.pt
checkpoint: data/checkpoints/pick-arranged.pt
