# Photos alone: the full-shape model of full.yaml trained on a cut-and-paste dataset of the
# thesis's size (1000 images of 9 objects) instead of the simulated piles, for 4 epochs
# (docs/paste.md compares it with full.pt). Make the data:
#   pilepick paste photos --out data/paste-in --views 12 --backgrounds 21
#   pilepick paste extract --photos data/paste-in/photos --out data/paste-objects
#   pilepick paste generate --objects data/paste-objects --backgrounds data/paste-in/backgrounds \
#     --images 1000 --per-image 9 --seed 2020 --out data/paste-train
name: paste-full
dataset: data/paste-train/coco_train.json
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 4
batch: 8
learning_rate: 0.002
weight_decay: 0.0001
seed: 1
model: data/models/paste-full.pt
checkpoint: data/checkpoints/paste-full.pt
