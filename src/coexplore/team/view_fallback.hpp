#pragma once
// The UGV's fallback when its harmonic field reaches no frontier (issue 18: never give up while
// something can be explored). Among cluttered obstacles the laser sees through gaps the UGV
// cannot drive through: the frontier-A cells it revealed lie beyond the inflated obstacles, out
// of its domain, yet other poses inside its domain would see more through those gaps. This is
// a next-best-view choice (Yamauchi's frontiers give no target; Gonzalez-Banos & Latombe 2002
// rank candidate poses by the unknown area they would see over the distance to reach them):
//   - candidates: the cells the UGV can drive to (Dijkstra over its configuration space), on a
//     lattice, the nearest first;
//   - gain: the unknown cells the laser would reach from a candidate on the belief (rays as
//     LaserScanner casts them, stopped by known obstacles and after max_unknown_m of unknown),
//     leaving out cells given up on before (`dead`);
//   - choice: the largest gain / (1 m + driving distance), among gains of at least min_gain.
// The caller marks the promised cells that stay unknown once the UGV stands at the view as
// dead, so that a view that cannot deliver is not chosen again.
#include <cstdint>
#include <vector>

#include "coexplore/map/belief_map.hpp"

namespace coex {

struct ViewParams {
    double laser_range_m = 6.0;
    int rays = 120;                 ///< per candidate, evenly spread over 360 degrees
    double max_unknown_m = 3.0;     ///< a ray stops after this much unknown space [m]
    int lattice_cells = 3;          ///< candidates every this many cells on both axes
    int max_candidates = 400;       ///< the nearest ones by driving distance
    int min_gain = 10;              ///< unknown cells a view must promise
    double min_distance_m = 0.5;    ///< views nearer than this are where the UGV already looks from
};

struct ViewChoice {
    std::vector<int> cells;     ///< the driving path, start first; empty when no view qualifies
    std::vector<int> promised;  ///< the unknown cells the view is expected to see
    int gain = 0;
    double distance_m = 0;
};

/// The best view from cell `start` over cells where passable[i] (8-connected, no corner cut).
ViewChoice best_view(const BeliefMap& belief, int start, const std::vector<std::uint8_t>& passable, const std::vector<std::uint8_t>& dead,
                     const ViewParams& params);

}  // namespace coex
