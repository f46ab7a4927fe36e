uav:
  max_accel_mps2: -2
