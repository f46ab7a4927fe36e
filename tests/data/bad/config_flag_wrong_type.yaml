uav:
  height_aware_prediction: maybe
