uav:
  max_speed_mps: .inf
