name: x
noise: {lateral_px: .inf}
