# pick.pt tuned with the mask loss weighed where another object is seen inside an object's
# box (mask_occluded_weight): there a full mask must be inferred, not read off the image, and
# the decisions need masks that reach under what lies on an object. Same data and schedule
# as configs/train/pick.yaml. Not adopted: its masks blur the edges of the objects in plain
# sight and reach no further under occluders (docs/segmentation-log.md, "The model perception
# runs"). Data:
#   pilepick dataset generate --config configs/datagen/crowded-train.yaml --out data/crowded-train
#   pilepick dataset generate --config configs/datagen/crowded-train-2.yaml --out data/crowded-train-2
name: pick-occluded
dataset: [data/crowded-train/coco_train.json, data/crowded-train-2/coco_train.json]
annotation: full
input: rgbd
input_size: [320, 240]
width: 32
epochs: 3
batch: 8
learning_rate: 0.0003
weight_decay: 0.0001
seed: 2
mask_occluded_weight: 4
init: datasets/models/pick.pt
model: data/models/pick-occluded.pt
checkpoint: data/checkpoints/pick-occluded.pt
