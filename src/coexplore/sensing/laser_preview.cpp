#include "coexplore/sensing/laser_preview.hpp"

#include <cmath>
#include <numbers>

#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

void preview_laser_view(const BeliefMap& belief, const std::vector<Vec2>& poses, const LaserPreviewParams& params,
                        std::vector<std::uint8_t>& seen) {
    const GridGeometry& g = belief.geometry();
    require(params.range_m > 0 && params.rays >= 1 && params.max_unknown_m >= 0, "preview_laser_view: bad parameters");
    require(seen.size() == static_cast<std::size_t>(g.size()), "preview_laser_view: one flag per cell expected");
    const double range2 = (params.range_m + 1e-9) * (params.range_m + 1e-9);
    for (const Vec2 p : poses)
        for (int k = 0; k < params.rays; ++k) {
            const double angle = 2.0 * std::numbers::pi * k / params.rays;
            const Vec2 end{p.x + params.range_m * std::cos(angle), p.y + params.range_m * std::sin(angle)};
            double unknown_m = 0;
            traverse_segment(g, p, end, [&](Cell c, double) {
                if (!g.contains(c)) return false;
                // The range to the cell centre, as LaserScanner measures it.
                const Vec2 centre = g.center(c);
                const double dx = centre.x - p.x, dy = centre.y - p.y;
                if (dx * dx + dy * dy > range2) return false;
                const int i = g.index(c);
                const CellState s = belief.state(i);
                if (s == CellState::Occupied || s == CellState::Outside) return false;
                if (s == CellState::Unknown && (unknown_m += g.resolution_m) > params.max_unknown_m) return false;
                seen[i] = 1;
                return true;
            });
        }
}

}  // namespace coex
