ugv:
  max_speed_mps: .nan
