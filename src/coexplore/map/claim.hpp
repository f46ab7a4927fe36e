#pragma once
// The claim rule of the team (README, "Team exploration"): a vehicle heading to a target leaves
// to it what lies around it. One rule for every claim: the UAVs' claims on the UGVs' frontier
// (team.uav_claim_radius_m), the UGVs' claims on the UAVs' gain (uav.ugv_claim_radius_m, frontier
// A and unknown cells) and the claims among vehicles of one kind (team.same_kind_claim_radius_m).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

/// flags[i] = 1 for every cell whose centre lies within radius_m of target (Euclidean, the
/// boundary included) and for which take(i) holds; other flags are left as they are. flags: a
/// std::vector or a ZeroedArray of std::uint8_t, one per cell of g.
template <typename Take, typename Flags>
void mark_claim(const GridGeometry& g, Vec2 target, double radius_m, Take&& take, Flags& flags) {
    if (!(radius_m > 0)) return;
    const Cell lo = g.cell_at({target.x - radius_m, target.y - radius_m}), hi = g.cell_at({target.x + radius_m, target.y + radius_m});
    for (int y = std::max(0, lo.y); y <= std::min(g.height - 1, hi.y); ++y)
        for (int x = std::max(0, lo.x); x <= std::min(g.width - 1, hi.x); ++x) {
            const Vec2 c = g.center(Cell{x, y});
            const int i = g.index(x, y);
            if (std::hypot(c.x - target.x, c.y - target.y) <= radius_m && take(i)) flags[static_cast<std::size_t>(i)] = 1;
        }
}

}  // namespace coex
