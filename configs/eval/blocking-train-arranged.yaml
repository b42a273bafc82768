# More piles for the learned blocking judges, as people leave them and as a real camera sees
# them: objects standing, nested, stacked or leaning (the shares of decisions-tune-arranged)
# and Kinect-like depth noise. blocking-train's piles are dropped and noise-free, so a judge
# fitted on them alone has never met a cup in a bowl or a border frayed by noise. A seed of
# its own; tools/train-model.sh runs it in two parts of 600 beside blocking-train's four.
name: blocking-train-arranged
piles: 1200
objects: 12
classes: all
seed: 4141
hidden_target_share: 0.1
segmenters: [oracle, net]
arrangements: {upright: 0.15, nested: 0.15, stacked: 0.1, leaning: 0.05}
noise: {}
