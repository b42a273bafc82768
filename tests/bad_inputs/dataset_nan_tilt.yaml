name: x
camera: {max_tilt_deg: .nan}
