# pick.pt's weights at a finer input, 512x384 instead of 320x240: thin slivers of objects
# and the edges of full masks get 1.6 times the pixels across. The network is fully convolutional,
# so the tuning starts from pick.pt; 2.56 times the compute per image. Not adopted: after its
# 2 epochs (48 min here) it finds fewer faint objects than pick.pt
# (docs/segmentation-log.md, "The model perception runs").
name: pick-512
dataset: [data/crowded-train/coco_train.json, data/crowded-train-2/coco_train.json]
annotation: full
input: rgbd
input_size: [512, 384]
width: 32
epochs: 2
batch: 8
learning_rate: 0.0003
weight_decay: 0.0001
seed: 2
init: datasets/models/pick.pt
model: data/models/pick-512.pt
checkpoint: data/checkpoints/pick-512.pt
