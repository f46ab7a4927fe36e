#pragma once
// What the UGV's laser is expected to see from poses it has not reached yet, predicted on the
// belief map: rays as LaserScanner casts them, stopped by known obstacles and by more unknown
// space than max_unknown_m (unknown space may hide an obstacle). The team uses it to leave to
// the UGV the cells its laser will see along the next metres of its trajectory (README,
// "Results"): the UAV flying there would see them only a little earlier.
#include <cstdint>
#include <vector>

#include "coexplore/map/belief_map.hpp"

namespace coex {

struct LaserPreviewParams {
    double range_m = 6.0;
    int rays = 240;               ///< rays per pose, evenly spread over 360 degrees
    double max_unknown_m = 3.0;   ///< a ray stops after this much unknown space
};

/// Sets seen[i] = 1 for every cell (free or unknown) a ray from one of the poses reaches;
/// leaves the other entries as they are. seen must have one entry per cell of the map.
void preview_laser_view(const BeliefMap& belief, const std::vector<Vec2>& poses, const LaserPreviewParams& params,
                        std::vector<std::uint8_t>& seen);

}  // namespace coex
