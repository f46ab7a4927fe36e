#pragma once
// Team coordination (d452a30): per-cell weights on the UAV's gains that favour what the UGV
// would reach last. A cell the UGV drives to in d metres weighs 1 + gain x min(d / distance_m, 1);
// obstacle tops (frontier B) weigh 1, since only the UAV can see them wherever the UGV is.
// What lies next to the UGV, its laser will see soon; what lies far along its roads, the UAV
// can clear in the meantime.
#include <cstdint>
#include <utility>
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

/// Per-cell weights equal to one value (`fill`) but at a few cells: set() records the cells it
/// changes, and reset() restores only those, so that weights over a map of 10^6 cells cost the
/// cells that differ, not the map.
struct SparseWeights {
    std::vector<float> values;
    std::vector<int> changed;  ///< cells that may differ from fill (a cell may appear twice)
    float fill = 1.0f;
    /// Every value to fill_value: only the changed cells when the size and the value are those of the last reset.
    void reset(std::size_t n, float fill_value) {
        if (values.size() != n || fill != fill_value) {
            values.assign(n, fill_value);
            fill = fill_value;
        } else {
            for (int i : changed) values[static_cast<std::size_t>(i)] = fill;
        }
        changed.clear();
    }
    void set(int i, float v) {
        values[static_cast<std::size_t>(i)] = v;
        changed.push_back(i);
    }
};

/// drivable(i), or drivable(x, y, i) with the cell's coordinates: whether the UGV may drive over
/// cell i (8-connected, no corner cutting); it is asked only of cells within distance_m
/// (chessboard) and their neighbours. A cell the UGV cannot reach weighs as one at distance_m.
/// out gets one weight per cell, 1 + gain but within distance_m and at frontier-B cells: the
/// cost is those cells, whatever the map's size.
template <typename Drivable>
void far_from_ugv_weights(const GridGeometry& g, int ugv_cell, Drivable&& drivable, const FrontierMap& frontiers, const FarFromUgvParams& params,
                          SparseWeights& out) {
    require(params.gain >= 0 && params.distance_m > 0, "far_from_ugv_weights: bad parameters");
    const double saturate_cells = params.distance_m / g.resolution_m;
    // Cells settle in order of distance: once one lies beyond distance_m, every other cell weighs
    // the full 1 + gain, so the search stops there.
    // (Dial's buckets: the distances of Dijkstra's algorithm, bit for bit, in linear time.)
    thread_local GridDistances d;  // working memory, reused by the next call on this thread
    grid_distances_within(g, ugv_cell, drivable, saturate_cells, d, GridDistanceOutput::Reached);
    out.reset(static_cast<std::size_t>(g.size()), static_cast<float>(1.0 + params.gain));
    for (std::size_t k = 0; k < d.touched.size(); ++k) {
        const double dist = d.touched_distance[k];
        if (dist < saturate_cells) out.set(d.touched[k], static_cast<float>(1.0 + params.gain * dist / saturate_cells));
    }
    for (int i : frontiers.cells())
        if (frontiers.type(i) == FrontierType::B) out.set(i, 1.0f);
}

/// The same as a plain vector of weights.
template <typename Drivable>
void far_from_ugv_weights(const GridGeometry& g, int ugv_cell, Drivable&& drivable, const FrontierMap& frontiers, const FarFromUgvParams& params,
                          std::vector<float>& weights) {
    SparseWeights w;
    far_from_ugv_weights(g, ugv_cell, std::forward<Drivable>(drivable), frontiers, params, w);
    weights = std::move(w.values);
}

}  // namespace coex
