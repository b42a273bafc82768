# A third round, measured and not adopted: pick.pt tuned on 3000 crowded piles it has never
# seen (crowded-train-3, a third seed). Its masks score a little better on thesis-test, its
# decisions worse (docs/segmentation-log.md, "The model perception runs"), so perception
# keeps pick.pt. Make the data first:
#   pilepick dataset generate --config configs/datagen/crowded-train-3.yaml --out data/crowded-train-3
name: pick-2
dataset: [data/crowded-train-3/coco_train.json]
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 3
batch: 8
learning_rate: 0.0003
weight_decay: 0.0001
seed: 3
init: datasets/models/pick.pt
model: data/models/pick-2.pt
checkpoint: data/checkpoints/pick-2.pt
