#pragma once
// Time allocation along a polyline: a trapezoidal velocity profile (accelerate at a, cruise at
// v, decelerate at a; a triangle when the path is too short) over the whole length, and each
// segment gets the time the profile spends on it.
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

/// Durations of the segments between consecutive points [s]; each at least min_duration_s.
std::vector<double> trapezoidal_durations(const std::vector<Vec2>& points, double speed_mps, double accel_mps2,
                                          double min_duration_s = 0.1);

}  // namespace coex
