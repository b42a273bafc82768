name: x
step_limit: 0
