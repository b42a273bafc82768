name: x
piles: 1
gripper: {dir}/no_gripper.yaml
