#pragma once
// Expected height of the surface the downward camera would see in each cell, for predicting what
// a pose will observe: the camera sees a surface at height z only within (altitude - z) tan(fov/2)
// of the point below it, so the top of a 1.8 m obstacle is seen from 2 m in a strip a tenth as
// wide as the ground footprint.
#include <vector>

#include "coexplore/map/belief_map.hpp"

namespace coex {

/// Cell i: free 0; occupied its seen height, or unseen_obstacle_m when only the laser saw it;
/// unknown the tallest expected height of its occupied 8-neighbours (an obstacle's unseen top
/// continues its sides), else 0.
float expected_surface_height(const BeliefMap& belief, int i, float unseen_obstacle_m);
/// The same for every cell.
void expected_surface_heights(const BeliefMap& belief, float unseen_obstacle_m, std::vector<float>& out);
/// The same for the cells of `window` (out gets one entry per cell of the grid; the others keep
/// their values).
void expected_surface_heights(const BeliefMap& belief, float unseen_obstacle_m, const GridBox& window, std::vector<float>& out);
/// The same into out[i], which holds one entry per cell of the grid.
void expected_surface_heights(const BeliefMap& belief, float unseen_obstacle_m, const GridBox& window, float* out);

}  // namespace coex
