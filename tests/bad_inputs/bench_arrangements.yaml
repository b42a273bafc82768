name: x
arrangements: {nested: -0.1}
