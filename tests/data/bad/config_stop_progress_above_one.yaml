sim:
  stop_progress: 1.5
