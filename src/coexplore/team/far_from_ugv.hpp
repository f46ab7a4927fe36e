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
#include "coexplore/map/grid_dijkstra.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

struct FarFromUgvParams {
    double gain = 1.0;        ///< weight added at distance_m and beyond (0: every weight 1)
    double distance_m = 8.0;  ///< driving distance at which the weight saturates
};

/// drivable(i): whether the UGV may drive over cell i (8-connected, no corner cutting); it is
/// asked only for cells within distance_m and their neighbours. A cell the UGV cannot reach
/// weighs as one at distance_m. weights gets one entry per cell.
template <typename Drivable>
void far_from_ugv_weights(const GridGeometry& g, int ugv_cell, Drivable&& drivable, const FrontierMap& frontiers, const FarFromUgvParams& params,
                          std::vector<float>& weights) {
    require(params.gain >= 0 && params.distance_m > 0, "far_from_ugv_weights: bad parameters");
    const double saturate_cells = params.distance_m / g.resolution_m;
    // Cells settle in order of distance: once one lies beyond distance_m, every other cell weighs
    // the full 1 + gain, so the search stops there.
    // (Dial's buckets: the distances of Dijkstra's algorithm, bit for bit, in linear time.)
    thread_local GridDistances d;  // working memory, reused by the next call on this thread
    grid_distances_within(g, ugv_cell, drivable, saturate_cells, d);
    weights.assign(static_cast<std::size_t>(g.size()), static_cast<float>(1.0 + params.gain));
    for (int i = 0; i < g.size(); ++i) {
        if (frontiers.type(i) == FrontierType::B) weights[i] = 1.0f;
        else if (d.distance_cells[i] < saturate_cells) weights[i] = static_cast<float>(1.0 + params.gain * d.distance_cells[i] / saturate_cells);
    }
}

}  // namespace coex
