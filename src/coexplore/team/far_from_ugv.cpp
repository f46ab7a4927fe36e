#include "coexplore/team/far_from_ugv.hpp"

#include "coexplore/map/grid_dijkstra.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

void far_from_ugv_weights(const GridGeometry& g, int ugv_cell, const std::vector<std::uint8_t>& drivable, const FrontierMap& frontiers,
                          const FarFromUgvParams& params, std::vector<float>& weights) {
    require(params.gain >= 0 && params.distance_m > 0, "far_from_ugv_weights: bad parameters");
    require(drivable.size() == static_cast<std::size_t>(g.size()), "far_from_ugv_weights: one flag per cell expected");
    const double saturate_cells = params.distance_m / g.resolution_m;
    // Cells settle in order of distance: once one lies beyond distance_m, every other cell weighs
    // the full 1 + gain, so the search stops there.
    // (Dial's buckets: the distances of Dijkstra's algorithm, bit for bit, in linear time.)
    thread_local GridDistances d;  // working memory, reused by the next call on this thread
    grid_distances_within(g, ugv_cell, [&](int i) { return drivable[i] != 0; }, saturate_cells, d);
    weights.assign(static_cast<std::size_t>(g.size()), static_cast<float>(1.0 + params.gain));
    for (int i = 0; i < g.size(); ++i) {
        if (frontiers.type(i) == FrontierType::B) weights[i] = 1.0f;
        else if (d.distance_cells[i] < saturate_cells) weights[i] = static_cast<float>(1.0 + params.gain * d.distance_cells[i] / saturate_cells);
    }
}

}  // namespace coex
