name: x
arrangements: {upright: 0.8, nested: 0.5}
