#pragma once
// Time allocation along a polyline: a trapezoidal velocity profile (accelerate at a from the
// start speed, cruise at v, decelerate at a to rest; a triangle when the path is too short) over
// the whole length, and each segment gets the time the profile spends on it.
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

/// The start speed for trapezoidal_durations: velocity v projected on the first segment of the
/// path, 0 when moving away from it (or when the segment has no length).
double speed_along_first_segment(const std::vector<Vec2>& points, Vec2 v);

/// Durations of the segments between consecutive points [s]; each at least min_duration_s.
/// start_speed_mps: the speed along the path at the first point (0: from rest).
std::vector<double> trapezoidal_durations(const std::vector<Vec2>& points, double speed_mps, double accel_mps2,
                                          double min_duration_s = 0.1, double start_speed_mps = 0.0);

}  // namespace coex
