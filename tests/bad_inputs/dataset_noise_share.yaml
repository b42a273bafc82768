name: x
noise: {share: 2}
