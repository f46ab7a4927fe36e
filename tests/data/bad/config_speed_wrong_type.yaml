ugv:
  max_speed_mps: fast
