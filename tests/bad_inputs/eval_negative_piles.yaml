name: x
piles: -3
