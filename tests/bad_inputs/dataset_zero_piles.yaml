name: x
piles: 0
