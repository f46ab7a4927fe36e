#pragma once
// Team coordination (d452a30): per-cell weights on the UAV's gains that favour what the UGV
// would reach last. A cell the UGV drives to in d metres weighs 1 + gain x min(d / distance_m, 1);
// obstacle tops (frontier B) weigh 1, since only the UAV can see them wherever the UGV is.
// What lies next to the UGV, its laser will see soon; what lies far along its roads, the UAV
// can clear in the meantime.
#include <cstdint>
#include <vector>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/grid.hpp"

namespace coex {

struct FarFromUgvParams {
    double gain = 1.0;        ///< weight added at distance_m and beyond (0: every weight 1)
    double distance_m = 8.0;  ///< driving distance at which the weight saturates
};

/// drivable: per-cell flags of the cells the UGV may drive over (8-connected, no corner
/// cutting); a cell it cannot reach weighs as one at distance_m. weights gets one entry per cell.
void far_from_ugv_weights(const GridGeometry& g, int ugv_cell, const std::vector<std::uint8_t>& drivable, const FrontierMap& frontiers,
                          const FarFromUgvParams& params, std::vector<float>& weights);

}  // namespace coex
