ugv:
  speed: 1.0
