name: x
piles: 1
gripper: {dir}/gripper_bad_tilt.yaml
