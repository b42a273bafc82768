# unseen-test through the depth camera's noise: the same piles and views, Kinect-like depth.
name: unseen-test-noisy
split: test
piles: 100
views_per_pile: 1
objects: 12
classes: all
seed: 61403
camera: {width: 640, height: 480, fx: 615, fy: 615, cx: 320, cy: 240, near: 0.3, far: 1.5, distance: 0.6, max_tilt_deg: 15, target_jitter: 0.02}
noise: {enabled: true}
lighting_jitter: 0.15
colour_jitter: 0.08
min_visible_fraction: 0.0075
