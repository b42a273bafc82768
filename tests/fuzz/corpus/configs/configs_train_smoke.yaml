# A few steps on the smoke dataset, for tests.
name: smoke
dataset: data/smoke/coco_train.json
annotation: full
input: rgbd
input_size: [160, 128]
width: 8
epochs: 2
batch: 2
learning_rate: 0.002
seed: 1
model: data/smoke-model.pt
