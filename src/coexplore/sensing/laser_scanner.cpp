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
    for (int k = 0; k < rays; ++k)
        walk_laser_ray(g, p, 2.0 * std::numbers::pi * k / rays, params_.range_m, [&](int i) {
            if (!world.explorable(i)) return false;
            const bool obstacle = world.is_obstacle(i);
            if (stamp_[i] != generation_) {
                stamp_[i] = generation_;
                out.push_back({i, obstacle ? CellState::Occupied : CellState::Free, -1.0f});
            }
            return !obstacle;
        });
    return out;
}

}  // namespace coex
