# Crowded piles as people leave them, to train on beside the dropped ones: a share of the
# objects standing, nested, stacked or leaning, and half the images through the depth
# noise with its parameters jittered by up to 30 %. A seed of its own.
name: arranged-train
split: train
piles: 2000
views_per_pile: 1
objects: 12
classes: all
seed: 2032
camera: {width: 640, height: 480, fx: 615, fy: 615, cx: 320, cy: 240, near: 0.3, far: 1.5, distance: 0.6, max_tilt_deg: 15, target_jitter: 0.02}
noise: {enabled: true, share: 0.5, jitter: 0.3}
arrangements: {upright: 0.15, nested: 0.15, stacked: 0.1, leaning: 0.05}
lighting_jitter: 0.15
colour_jitter: 0.08
min_visible_fraction: 0.0075
