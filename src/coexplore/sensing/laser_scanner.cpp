#include "coexplore/sensing/laser_scanner.hpp"

#include <cmath>
#include <numbers>

#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

LaserScanner::LaserScanner(LaserParams params) : params_(params) {
    require(params.range_m > 0.0, "LaserScanner: range must be positive");
    require(params.angular_resolution_deg > 0.0 && params.angular_resolution_deg <= 90.0,
            "LaserScanner: angular resolution must be in (0, 90] degrees");
}

Observation LaserScanner::scan(const World& world, Vec2 p) {
    const GridGeometry& g = world.geometry();
    if (stamp_.size() != static_cast<std::size_t>(g.size())) stamp_.assign(static_cast<std::size_t>(g.size()), 0);
    if (++generation_ == 0) {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        generation_ = 1;
    }
    Observation out;
    const int rays = static_cast<int>(std::lround(360.0 / params_.angular_resolution_deg));
    for (int k = 0; k < rays; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / rays;
        const Vec2 end{p.x + params_.range_m * std::cos(angle), p.y + params_.range_m * std::sin(angle)};
        traverse_segment(g, p, end, [&](Cell c, double) {
            if (!g.contains(c)) return false;
            // The range is measured to the cell centre so coverage is the disk of the range.
            const Vec2 centre = g.center(c);
            if (std::hypot(centre.x - p.x, centre.y - p.y) > params_.range_m + 1e-9) return false;
            const int i = g.index(c);
            if (!world.explorable(i)) return false;
            const bool obstacle = world.is_obstacle(i);
            if (stamp_[i] != generation_) {
                stamp_[i] = generation_;
                out.push_back({i, obstacle ? CellState::Occupied : CellState::Free, -1.0f});
            }
            return !obstacle;
        });
    }
    return out;
}

}  // namespace coex
