# More crowded piles, with another seed: 2000 images of 12 objects, for the model perception
# runs (configs/train/pick.yaml) to learn piles rather than its 1000 crowded-train images.
name: crowded-train-2
split: train
piles: 2000
views_per_pile: 1
objects: 12
classes: all
seed: 2031
camera: {width: 640, height: 480, fx: 615, fy: 615, cx: 320, cy: 240, near: 0.3, far: 1.5, distance: 0.6, max_tilt_deg: 15, target_jitter: 0.02}
noise: {enabled: false}
lighting_jitter: 0.15
colour_jitter: 0.08
min_visible_fraction: 0.0075
