name: x
dataset: d
model: m.pt
learning_rate: -1
