name: x
dataset: d
model: m.pt
input_size: [32, 32]
