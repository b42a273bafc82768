# The reference hand without its suction cup: what the jaws alone can take. Keys left out
# keep the reference sizes, those of configs/gripper.yaml.
suction: {diameter: 0}
