name: x
dataset: nowhere
model: m.pt
