name: x
split: ../up
