ugv:
  max_speed_mps: [1.0
