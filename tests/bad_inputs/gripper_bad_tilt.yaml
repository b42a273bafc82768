suction: {diameter: 0.03, max_tilt_deg: 120}
