sim:
  time_step_s: 0.1
  sensor_rate_hz: .nan
