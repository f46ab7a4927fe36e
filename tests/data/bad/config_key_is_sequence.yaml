? [ugv, uav]
: 1
