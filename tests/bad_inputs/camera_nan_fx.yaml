width: 64
height: 48
fx: .nan
fy: 60
cx: 32
cy: 24
