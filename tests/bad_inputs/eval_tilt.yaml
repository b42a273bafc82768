name: x
camera_max_tilt_deg: 90
