# pick.pt with a seen head: the part of each object the camera sees, learned beside the
# frozen detector and full masks, on 3000 crowded piles pick.pt never saw (so the head
# learns on features as perception meets them). Fusion takes the seen masks as each
# object's own surface (docs/segmentation-log.md, "A seen head"). Not kept in datasets/models/:
# it is only the start of pick-seen-px.pt, the model perception runs, whose config
# (pick-seen-px.yaml) reads it from data/models/ (docs/models.md, "pick-seen.pt"). Make the
# data first:
#   pilepick dataset generate --config configs/datagen/crowded-train-3.yaml --out data/crowded-train-3
name: pick-seen
dataset: [data/crowded-train-3/coco_train.json]
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 3
batch: 8
learning_rate: 0.001
weight_decay: 0.0001
seed: 4
seen_head: true
seen_head_only: true
init: datasets/models/pick.pt
model: data/models/pick-seen.pt
checkpoint: data/checkpoints/pick-seen.pt
