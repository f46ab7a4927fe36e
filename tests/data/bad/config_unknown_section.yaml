robot:
  speed: 1.0
